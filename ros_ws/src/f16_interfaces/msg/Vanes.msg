# /sensors/vanes: the AoA and sideslip vanes (wind axes).
std_msgs/Header header
float64 alpha_rad  # angle of attack (rad)
float64 beta_rad   # sideslip (rad)
