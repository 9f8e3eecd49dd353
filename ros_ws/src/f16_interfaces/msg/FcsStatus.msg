# /fcs/status: the control law's status of one frame.
std_msgs/Header header
float64 nz_cmd_g               # pilot Nz command increment (g)
float64 nz_target_g            # command-model target of the next frame (g)
uint32 input_faults            # bit i: f16_fcs.fcs.INPUTS[i] rejected this frame
bool elevator_saturated        # the elevator command is position- or rate-limited
bool autothrottle_on
float64 nz_cmd_limited_g       # the command increment after the AoA and g limiters (g)
uint8 protection_active        # bits: 1 AoA, 2 +g, 4 -g limiter active
uint8 schedule_out_of_range    # bit i: f16_fcs.schedule.VARIABLES[i] outside the grid
bool failsafe                  # the controller holds its last command (inputs missing)
