"""ROS 2 adapter of the scenario player (the only place in f16_sim that imports rclpy)."""
