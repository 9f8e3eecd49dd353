"""Bring-up of the F-16 SIL graph: the recorder node (rosbag2 / MCAP via rosbags), the bag
reader, the in-process graph, the multi-process launcher ``f16-sil`` and its report."""
