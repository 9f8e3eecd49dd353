# /plant/frame: one tick per control frame (lockstep), stamped with the frame's sim time.
# For every sensor topic, in the order of `topics` (the topic names, fixed for a flight):
# the stamp of the last message published and how many were published so far.
std_msgs/Header header
string[] topics            # sensor topic names (relative)
float64[] last_stamp_s     # stamp of the last message published on topics[i] (s; -1: none yet)
uint64[] published         # messages published on topics[i] so far (count)
