# /fcs/actuator_cmd: the commands of one frame, stamped with the frame they answer (body frame).
std_msgs/Header header
float64 throttle      # (0..1)
float64 elevator_rad  # trailing edge down positive (rad)
float64 aileron_rad   # (rad)
float64 rudder_rad    # (rad)
