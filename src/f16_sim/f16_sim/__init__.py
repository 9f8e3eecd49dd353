"""Offline closed-loop runner of the F-16 SIL stack (ROS-free): scenarios, lockstep run, metrics."""

__version__ = "0.1.0"
