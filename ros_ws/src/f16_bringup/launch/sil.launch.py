"""ROS 2 launch file for a full ROS 2 install (``ros2 launch f16_bringup sil.launch.py
scenario:=sil_default out:=out/sil/launch``): the nodes of ``f16-sil`` with the same parameters,
built by the same function (``f16_bringup.bringup.plan``: the nodes' parameter files, the
scenario's initial condition, duration, seed and estimator settings, the output files); the
launch shuts down when the plant ends the flight. The report and the count check are
``f16-sil``'s. Not run live here: these machines have no ``launch`` / ``launch_ros`` packages
(a unit test checks the description against ``f16-sil``'s)."""

from f16_bringup.bringup import plan
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, EmitEvent, OpaqueFunction, RegisterEventHandler
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

NETWORK = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}   # the project's network rule


def nodes(context, *args, **kwargs):
    """The plan's nodes for the launch arguments (resolved at launch time)."""
    scenario = LaunchConfiguration("scenario").perform(context)
    out = LaunchConfiguration("out").perform(context)
    mode = LaunchConfiguration("mode").perform(context)
    sensor_qos = LaunchConfiguration("sensor_qos").perform(context)
    actions = []
    for name, spec in plan(scenario, out, mode=mode, sensor_qos=sensor_qos).items():
        node = Node(package=spec.package, executable=spec.executable, name=name,
                    parameters=[str(spec.params), spec.overrides], additional_env=NETWORK)
        actions.append(node)
        if name == "plant":
            actions.append(RegisterEventHandler(OnProcessExit(target_action=node,
                                                              on_exit=[EmitEvent(event=Shutdown())])))
    return actions


def generate_launch_description() -> LaunchDescription:
    return LaunchDescription([
        DeclareLaunchArgument("scenario", default_value="sil_default", description="scenario name or file"),
        DeclareLaunchArgument("out", default_value="out/sil/launch", description="output directory"),
        DeclareLaunchArgument("mode", default_value="lockstep", description="lockstep | realtime"),
        DeclareLaunchArgument("sensor_qos", default_value="reliable",
                              description="/sensors/* QoS: reliable | best_effort (realtime only)"),
        OpaqueFunction(function=nodes),
    ])
