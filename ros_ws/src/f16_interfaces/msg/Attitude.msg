# /sensors/attitude: Euler angles of the body (FRD) frame in the earth (NED) frame, 3-2-1.
std_msgs/Header header
float64 phi_rad    # bank (rad)
float64 theta_rad  # pitch (rad)
float64 psi_rad    # heading (rad)
