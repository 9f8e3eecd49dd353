"""Offline longitudinal design of the F-16 (ROS-free). Work in progress: LQRy and the design grid."""

from f16_design.lqry import LqryResult, lqry

__version__ = "0.1.0"
__all__ = ["LqryResult", "lqry"]
