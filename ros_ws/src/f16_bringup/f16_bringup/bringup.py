"""One bring-up description of the SIL graph (issue 12): which nodes run, as which executable,
with which parameter file and which per-flight parameters. ``f16-sil`` (``SilLaunch``), the
in-process graph (``InProcessGraph``) and ``sil.launch.py`` all build their nodes with ``plan``,
so the three fly the same graph. No rclpy here.

Per-flight parameters, on top of each node's parameter file (``ros_ws/params``):
- from the scenario (``f16_nodes.scenario_node.graph_settings``): the plant's initial
  condition, duration, step, sensor seed and noise; the controller's AoA source and gain scale;
  the estimator's settings; the scenario node's scenario;
- from the flight: the plant's mode, the recorder's bag directory, the count and timing files
  under the output directory (when there is one); without a recorder the plant starts when the
  three flight-computer nodes have subscribed; in real-time mode the recorder's nice increment
  and every node's CPUs (``realtime_cpus``);
- the caller's overrides, last.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import yaml
from f16_plant.loading import InputError, Strict, load
from f16_plant.topic_contract import SENSOR_TOPICS
from pydantic import Field

REALTIME_RECORDER_NICE = 10    # real-time mode: the recorder (not in the loop) yields the CPU to the loop


def realtime_cpus(names, available: set[int] | None = None) -> dict[str, str]:
    """Real-time mode's CPU placement (``cpu_affinity`` per node), with two or more CPUs: the
    plant and the recorder on the first, the flight computer's nodes on the others, so the
    plant's frame (simulate, publish the sensors, tick) is not pre-empted by the nodes its
    messages wake. Measured on 2 cores, sil_default (bench_ros_graph, 3 runs each): control
    period p99 12.0-12.5 ms against 13.3-14.1 ms unpinned (README). One CPU: no pinning."""
    cpus = sorted(os.sched_getaffinity(0) if available is None else available)
    if len(cpus) < 2:
        return {}
    first, rest = str(cpus[0]), ",".join(str(c) for c in cpus[1:])
    return {n: first if n in ("plant", "recorder") else rest for n in names}


UNRECORDED_READY = ",".join(["/plant/frame:estimator+controller+scenario"]
                            + [f"{t.name}:estimator+controller" for t in SENSOR_TOPICS])


def default_bringup() -> Path:
    """The bring-up description: $F16_BRINGUP, else the package's ``config/bringup.yaml`` next to
    this module (the source tree, an editable or a ``colcon build --symlink-install``), else the
    installed one in the package's share directory (a plain ``colcon build``, via the ament index)."""
    if os.environ.get("F16_BRINGUP"):
        return Path(os.environ["F16_BRINGUP"])
    here = Path(__file__).resolve().parents[1] / "config" / "bringup.yaml"
    if here.is_file():
        return here
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory("f16_bringup")) / "config" / "bringup.yaml"


@dataclass(frozen=True)
class NodeSpec:
    """One node of the plan: its executable and parameter file, and its per-flight parameters."""

    name: str
    package: str
    executable: str
    module: str
    params: Path
    overrides: dict = field(default_factory=dict)

    def file_parameters(self) -> dict:
        """The parameters its file gives this node (the ``/**/name`` or ``name`` entry)."""
        d = yaml.safe_load(self.params.read_text()) or {}
        out: dict = {}
        for key in (f"/**/{self.name}", self.name, f"/{self.name}"):
            out |= (d.get(key) or {}).get("ros__parameters", {})
        return out


class _NodeEntry(Strict):
    package: str = Field(min_length=1)
    executable: str = Field(min_length=1)
    module: str = Field(pattern=r"^[A-Za-z_][\w.]*$")
    params: str = Field(min_length=1)


class BringupFile(Strict):
    """``bringup.yaml``: schema_version 1 and the nodes (name -> package, executable, module,
    params file relative to the description), started in this order."""

    schema_version: Literal[1]
    nodes: dict[str, _NodeEntry]


def load_bringup(path: str | Path) -> dict[str, NodeSpec]:
    """The bring-up description (``BringupFile``); InputError naming the file and the field."""
    path = Path(path)
    f = load(path, BringupFile, "bring-up description")
    out = {}
    for name, n in f.nodes.items():
        p = (path.parent / n.params).resolve()
        if not p.is_file():
            raise InputError(f"{path}: 'nodes.{name}.params': no file {p}")
        out[name] = NodeSpec(name, n.package, n.executable, n.module, p)
    for need in ("plant", "estimator", "controller", "scenario"):
        if need not in out:
            raise InputError(f"{path}: the graph needs a node {need!r} (has {', '.join(out)})")
    return out


def plan(scenario: str | Path, out_dir: str | Path | None = None, *, mode: str = "lockstep",
         record: bool = True, bringup: str | Path | None = None, params: dict | None = None,
         sensor_qos: str = "reliable", pin: bool = True) -> dict[str, NodeSpec]:
    """The nodes of one flight in start order, with their per-flight parameters (module
    docstring). ``out_dir`` None: no count, timing or bag files (the recorder then needs its
    ``bag_dir`` in ``params``). ``sensor_qos`` best_effort (the sensor-data profile on the
    /sensors/* streams) is for real-time mode only: lockstep needs every sample. ``pin`` False:
    real-time mode without the CPU placement (``realtime_cpus``)."""
    from f16_nodes.scenario_node import graph_settings
    from f16_sim.scenario import load_scenario

    specs = load_bringup(bringup or default_bringup())
    if not record:
        specs.pop("recorder", None)
    over: dict[str, dict] = {n: {} for n in specs}
    if out_dir is not None:
        out = Path(out_dir)
        for n in specs:
            over[n]["counts_file"] = str(out / "counts" / f"{n}.json")
        over["plant"]["stats_file"] = str(out / "counts" / "plant_timing.json")
        if record:
            over["recorder"]["bag_dir"] = str(out / "bag")
    over["plant"]["mode"] = mode
    if record and mode == "realtime":
        over["recorder"]["cpu_nice"] = REALTIME_RECORDER_NICE
    if mode == "realtime" and pin:
        for n, cpus in realtime_cpus(specs).items():
            over[n]["cpu_affinity"] = cpus
    if sensor_qos not in ("reliable", "best_effort"):
        raise InputError(f"sensor QoS {sensor_qos!r}: expected reliable or best_effort")
    if sensor_qos == "best_effort" and mode != "realtime":
        raise InputError(f"sensor QoS best_effort is for real-time mode, not {mode}: lockstep needs "
                         "every sample")
    for n in ("plant", "estimator", "controller"):
        over[n]["sensor_qos"] = sensor_qos
    over["scenario"]["scenario"] = str(scenario)
    if not record:
        over["plant"]["ready_subscriptions"] = UNRECORDED_READY
    for n, p in graph_settings(load_scenario(scenario)).items():
        over[n] |= p
    for n, p in (params or {}).items():
        if n not in over:
            raise InputError(f"parameters for a node {n!r} that the graph does not have ({', '.join(over)})")
        over[n] |= p
    return {n: NodeSpec(s.name, s.package, s.executable, s.module, s.params, over[n])
            for n, s in specs.items()}
