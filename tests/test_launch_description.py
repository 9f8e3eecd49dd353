"""``sil.launch.py`` describes the graph ``f16-sil`` flies (issue 12): the same nodes, packages,
executables, parameter files and per-flight parameters, built by the one bring-up function, and
a shutdown when the plant ends. The ``launch`` / ``launch_ros`` packages are not on these
machines, so they are replaced by recorders of what the file asks them to build."""

from __future__ import annotations

import importlib.util
import sys
import types
from pathlib import Path

import pytest

LAUNCH_FILE = Path(__file__).resolve().parents[1] / "ros_ws/src/f16_bringup/launch/sil.launch.py"


class _Recorded:
    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


def _fake_launch(monkeypatch):
    names = {
        "launch": ["LaunchDescription"],
        "launch.actions": ["DeclareLaunchArgument", "EmitEvent", "OpaqueFunction", "RegisterEventHandler"],
        "launch.event_handlers": ["OnProcessExit"],
        "launch.events": ["Shutdown"],
        "launch_ros": [],
        "launch_ros.actions": ["Node"],
    }
    for mod, classes in names.items():
        m = types.ModuleType(mod)
        for c in classes:
            setattr(m, c, type(c, (_Recorded,), {}))
        monkeypatch.setitem(sys.modules, mod, m)

    class LaunchConfiguration:
        def __init__(self, name):
            self.name = name

        def perform(self, context):
            return context[self.name]

    subs = types.ModuleType("launch.substitutions")
    subs.LaunchConfiguration = LaunchConfiguration
    monkeypatch.setitem(sys.modules, "launch.substitutions", subs)


@pytest.fixture
def described(monkeypatch):
    pytest.importorskip("rclpy")
    _fake_launch(monkeypatch)
    spec = importlib.util.spec_from_file_location("sil_launch", LAUNCH_FILE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    ld = mod.generate_launch_description()
    args = {a.args[0]: a.kwargs["default_value"] for a in ld.args[0]
            if type(a).__name__ == "DeclareLaunchArgument"}
    opaque = [a for a in ld.args[0] if type(a).__name__ == "OpaqueFunction"]
    return args, opaque[0].kwargs["function"]


def test_the_launch_file_builds_the_graph_f16_sil_flies(described, tmp_path):
    from f16_bringup.launcher import SilLaunch

    args, build = described
    assert args == {"scenario": "sil_default", "out": "out/sil/launch", "mode": "lockstep",
                    "sensor_qos": "reliable"}
    actions = build({"scenario": "nz_step_aft_cg", "out": str(tmp_path), "mode": "lockstep",
                     "sensor_qos": "reliable"})
    nodes = [a for a in actions if type(a).__name__ == "Node"]
    sil = SilLaunch("nz_step_aft_cg", tmp_path, domain_id=7)
    assert [n.kwargs["name"] for n in nodes] == list(sil.specs)
    for n in nodes:
        name = n.kwargs["name"]
        s = sil.specs[name]
        assert (n.kwargs["package"], n.kwargs["executable"]) == (s.package, s.executable)
        file, overrides = n.kwargs["parameters"]
        assert file == str(s.params) and overrides == sil.params[name], name
        assert n.kwargs["additional_env"] == {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    plant = nodes[[n.kwargs["name"] for n in nodes].index("plant")]
    assert plant.kwargs["parameters"][1]["xcg"] == 0.38           # the scenario's, not the default
    assert plant.kwargs["parameters"][1]["duration_s"] == 12.0
    handlers = [a for a in actions if type(a).__name__ == "RegisterEventHandler"]
    assert len(handlers) == 1
    on_exit = handlers[0].args[0]
    assert on_exit.kwargs["target_action"] is plant
    assert [type(e.kwargs["event"]).__name__ for e in on_exit.kwargs["on_exit"]] == ["Shutdown"]


def test_the_in_process_graph_has_the_parameters_of_f16_sil(tmp_path):
    """The in-process graph builds its nodes from the same plan: every parameter a node of
    ``f16-sil`` gets from its file or the flight (except the per-run files) it gets too."""
    pytest.importorskip("rclpy")
    from f16_bringup.bringup import plan

    sil = plan("sil_default", tmp_path)
    mem = plan("sil_default", None, params={"recorder": {"bag_dir": str(tmp_path / "bag")}})
    for name, s in sil.items():
        want = {k: v for k, v in (s.file_parameters() | s.overrides).items()
                if k not in ("counts_file", "stats_file")}
        assert mem[name].file_parameters() | mem[name].overrides == want, name


def test_best_effort_sensor_streams_are_for_real_time_mode_only(tmp_path):
    """Issue 12 (item 7): the sensor-data (best-effort) profile on /sensors/* can be asked for in
    real-time mode, where the plant, the estimator and the controller all get it; lockstep,
    which needs every sample, refuses it by name, as does an unknown profile."""
    from f16_bringup.bringup import plan
    from f16_plant.loading import InputError

    rt = plan("sil_default", tmp_path, mode="realtime", sensor_qos="best_effort")
    assert {n for n, s in rt.items() if s.overrides.get("sensor_qos") == "best_effort"} == {
        "plant", "estimator", "controller"}
    assert plan("sil_default", tmp_path)["plant"].overrides["sensor_qos"] == "reliable"
    with pytest.raises(InputError, match="best_effort is for real-time mode, not lockstep"):
        plan("sil_default", tmp_path, sensor_qos="best_effort")
    with pytest.raises(InputError, match="'fast'"):
        plan("sil_default", tmp_path, mode="realtime", sensor_qos="fast")


def test_the_recorder_yields_the_cpu_in_real_time_mode_only(tmp_path):
    """Issue 12 (item 2): in real-time mode the recorder, which is not in the control loop, runs
    at nice 10 so that the loop's processes get the CPU first; lockstep leaves it at 0."""
    from f16_bringup.bringup import REALTIME_RECORDER_NICE, plan

    assert REALTIME_RECORDER_NICE == 10
    assert plan("sil_default", tmp_path, mode="realtime")["recorder"].overrides["cpu_nice"] == 10
    assert "cpu_nice" not in plan("sil_default", tmp_path)["recorder"].overrides
    rt = plan("sil_default", tmp_path, mode="realtime")
    assert all("cpu_nice" not in s.overrides for n, s in rt.items() if n != "recorder")


def test_a_real_time_deadline_is_slept_to_never_run_early(monkeypatch):
    """``realtime_due``: a past deadline is due at once; one beyond the horizon is not due (the
    timer comes back); one within it is slept to, and the call returns only once it has passed
    (the clock is faked: no wall-clock bound is asserted)."""
    pytest.importorskip("rclpy")
    from f16_nodes import node_util

    now = [100.0]
    slept = []
    monkeypatch.setattr(node_util.time, "monotonic", lambda: now[0])

    def sleep(s):
        slept.append(s)
        now[0] += s
    monkeypatch.setattr(node_util.time, "sleep", sleep)
    assert node_util.realtime_due(99.0, 0.5, 0.002) and slept == []
    assert not node_util.realtime_due(100.0, 0.005, 0.002) and slept == []
    assert node_util.realtime_due(100.0, 0.0015, 0.002)
    assert slept == [pytest.approx(0.0015)] and now[0] >= 100.0015
