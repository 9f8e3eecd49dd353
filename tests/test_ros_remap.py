"""ROS remapping works on the nodes (issue 13, item 7): a node started with a namespace and a
topic remap rule offers the remapped name and not the contract's one."""

from __future__ import annotations

import subprocess
import sys
import time

import pytest

pytest.importorskip("rclpy")


@pytest.mark.slow
def test_a_remapped_plant_node_publishes_under_the_new_name(ros_env, domain_id):
    import rclpy

    cmd = [sys.executable, "-m", "f16_nodes.plant_node", "--ros-args",
           "-r", "__ns:=/ac7", "-r", "sensors/imu:=imu_remapped"]
    p = subprocess.Popen(cmd, env=ros_env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = rclpy.create_node("remap_probe", context=ctx)
    try:
        names: set[str] = set()
        deadline = time.monotonic() + 60.0           # not a timing assertion: a bound on the wait
        want = {"/ac7/imu_remapped", "/ac7/sensors/air_data"}        # discovered one by one
        while time.monotonic() < deadline and not want <= names and p.poll() is None:
            time.sleep(0.2)
            names = {n for n, _ in node.get_topic_names_and_types()}
        assert "/ac7/imu_remapped" in names, (sorted(names), p.poll())
        assert "/ac7/sensors/imu" not in names and "/sensors/imu" not in names
        assert "/ac7/sensors/air_data" in names          # the rest stays under the namespace
    finally:
        node.destroy_node()
        rclpy.shutdown(context=ctx)
        p.terminate()
        p.wait(timeout=30)
