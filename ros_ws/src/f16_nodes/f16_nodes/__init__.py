"""The ROS 2 nodes of the F-16 SIL graph: plant, estimator, controller and scenario, thin adapters
of the ROS-free cores in ``src/`` on one frame-synced base (``node_util.FrameNode``), the SIL
topic contract (``topics``) and the fault-injection messages (``injection``). The only package
besides ``f16_bringup`` that imports rclpy."""
