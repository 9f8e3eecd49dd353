"""ROS 2 launch file for a full ROS 2 install (``ros2 launch ros_ws/launch/sil.launch.py``): the
same nodes as ``f16-sil``, read from the same description (``ros_ws/bringup.yaml``), with the
params files' defaults: the scenario-derived parameters (initial condition, duration, estimator
settings) and the end-of-flight shutdown are what ``f16-sil`` adds. Untested here: these machines
have no ``launch`` / ``launch_ros`` packages."""

from pathlib import Path

import yaml
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

WS = Path(__file__).resolve().parents[1]


def generate_launch_description() -> LaunchDescription:
    d = yaml.safe_load((WS / "bringup.yaml").read_text())
    nodes = [DeclareLaunchArgument("scenario", default_value="sil_default")]
    for name, n in d["nodes"].items():
        params = [str(WS / n["params"])]
        if name == "scenario":
            params.append({"scenario": LaunchConfiguration("scenario")})
        if name == "recorder":
            params.append({"bag_dir": "out/sil/bag"})
        nodes.append(Node(package=n["package"], executable=n["executable"], name=name, parameters=params,
                          additional_env={"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}))
    return LaunchDescription(nodes)
