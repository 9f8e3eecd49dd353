# /sensors/surfaces: measured surface positions (body frame; trailing edge down positive).
std_msgs/Header header
float64 elevator_rad  # elevator (rad)
float64 lef_rad       # leading-edge flap (rad)
