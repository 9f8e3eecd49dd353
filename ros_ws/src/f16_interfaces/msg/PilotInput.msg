# /pilot/input: the scenario's pilot and mode inputs, one per frame.
std_msgs/Header header
float64 nz_cmd_g            # Nz command increment (g)
float64 stick_force_n       # stick force, pull positive (N); NaN: not given (nz_cmd_g is flown)
float64 roll_rate_cmd_rps   # roll-rate command (rad/s)
float64 throttle            # throttle when the autothrottle is off (0..1)
bool autothrottle           # autothrottle on
float64 speed_ref_mps       # autothrottle speed (m/s); NaN: the speed at engagement
