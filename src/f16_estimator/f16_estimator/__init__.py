"""Angle-of-attack estimation (ROS-free): model-based AoA from the TP-1538 aero database,
kinematic AoA rate, complementary filter, vane monitor and transient-free switchover."""

__version__ = "0.1.0"
