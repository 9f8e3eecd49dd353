"""ROS 2 adapter of the AoA estimator (the only place in f16_estimator that imports rclpy)."""
