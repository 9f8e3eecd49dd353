# /sensors/air_data: air-data computer outputs. Stamp: measurement time; frame_id: wind frame.
std_msgs/Header header
float64 vt_mps     # true airspeed (m/s)
float64 mach       # Mach number (1)
float64 alt_m      # pressure altitude (m)
