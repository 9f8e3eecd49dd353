"""The whole SIL graph in one process on one executor (lockstep): for the tests that compare it
with the offline runner and for the in-process benchmark. Each graph has its own rclpy context
on its own domain ID, with loopback-only discovery."""

from __future__ import annotations

import os
import time
from pathlib import Path

import rclpy
from f16_estimator.ros.estimator_node import EstimatorNode
from f16_fcs.ros.controller_node import ControllerNode
from f16_plant.ros.plant_node import PlantNode
from f16_sim.ros.scenario_node import ScenarioNode
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from f16_bringup.recorder_node import RecorderNode


def _overrides(d: dict) -> list[Parameter]:
    return [Parameter(k, value=v) for k, v in d.items()]


class InProcessGraph:
    """Plant, estimator, controller, scenario (and a recorder if ``bag_dir``) nodes on one
    single-threaded executor. ``params`` = {node name: {parameter: value}} on top of the defaults."""

    def __init__(self, scenario: str, domain_id: int, *, bag_dir: str | Path | None = None,
                 params: dict[str, dict] | None = None):
        if not 1 <= domain_id <= 101:
            raise ValueError(f"domain_id must be in 1..101, got {domain_id}")
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        params = params or {}
        n_frame = 3 + (bag_dir is not None)
        sim = {"use_sim_time": True}
        spec = {"plant": (PlantNode, {"ready_subscriptions": f"/plant/frame:{n_frame}"}),
                "estimator": (EstimatorNode, sim), "controller": (ControllerNode, sim),
                "scenario": (ScenarioNode, sim | {"scenario": str(scenario)})}
        if bag_dir is not None:
            spec["recorder"] = (RecorderNode, {"bag_dir": str(bag_dir)})
        self.nodes = {}
        self.executor = SingleThreadedExecutor(context=self.ctx)
        try:
            for name, (cls, p) in spec.items():
                self.nodes[name] = cls(context=self.ctx, parameter_overrides=_overrides(p | params.get(name, {})))
                self.executor.add_node(self.nodes[name])
        except Exception:
            self.close()
            raise

    @property
    def plant(self) -> PlantNode:
        return self.nodes["plant"]

    def flight_time_s(self) -> float:
        sim = self.plant.sim
        return sim.t_s if sim is not None else -1.0

    def spin_until(self, cond, timeout_s: float = 600.0, hook=None) -> None:
        """Spin until ``cond()`` (or the flight ends); ``hook(graph)`` runs after every callback."""
        t0 = time.monotonic()
        while not cond() and not self.plant.done:
            self.executor.spin_once(timeout_sec=0.05)
            if hook is not None:
                hook(self)
            if time.monotonic() - t0 > timeout_s:
                raise TimeoutError(f"graph did not finish in {timeout_s} s (flight time {self.flight_time_s():.2f} s)")

    def run(self, timeout_s: float = 600.0, hook=None) -> float:
        """Fly to the end; returns the wall time (s)."""
        t0 = time.monotonic()
        self.spin_until(lambda: False, timeout_s, hook)
        t1 = time.monotonic()
        end = t1 + 0.3                               # let the last messages reach the recorder
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)
        return t1 - t0

    def close(self) -> None:
        for n in self.nodes.values():
            n.close()
            self.executor.remove_node(n)
            n.destroy_node()
        self.nodes = {}
        self.executor.shutdown(timeout_sec=1.0)
        if self.ctx.ok():
            rclpy.shutdown(context=self.ctx)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
