"""ROS 2 adapter of the flight control system (the only place in f16_fcs that imports rclpy)."""
