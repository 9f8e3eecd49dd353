"""ROS 2 adapters of the plant (the only place in f16_plant that imports rclpy): the SIL topic
contract shared by every node (``topics``), node helpers (``node_util``) and the plant node."""
