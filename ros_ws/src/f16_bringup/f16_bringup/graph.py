"""The whole SIL graph in one process on one executor (lockstep): for the tests that compare it
with the offline runner and for the in-process benchmark. Each graph has its own rclpy context
on its own domain ID, with loopback-only discovery."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import rclpy
from f16_nodes.controller_node import ControllerNode
from f16_nodes.estimator_node import EstimatorNode
from f16_nodes.node_util import NodeStartError, make_executor, network_safe_env, poll_once
from f16_nodes.plant_node import PlantNode
from f16_nodes.scenario_node import ScenarioNode
from rclpy.parameter import Parameter

from f16_bringup.bringup import plan
from f16_bringup.lifecycle import BringupError, bring_up
from f16_bringup.recorder_node import RecorderNode


def _overrides(d: dict) -> list[Parameter]:
    return [Parameter(k, value=v) for k, v in d.items()]


class InProcessGraph:
    """Plant, estimator, controller, scenario (and a recorder if ``bag_dir``) nodes on one
    executor, with the parameters of the shared bring-up plan (``f16_bringup.bringup.plan``: the
    nodes' parameter files and the flight's parameters, as ``f16-sil``); ``params`` = {node name:
    {parameter: value}} on top."""

    def __init__(
        self,
        scenario: str,
        domain_id: int,
        *,
        bag_dir: str | Path | None = None,
        params: dict[str, dict] | None = None,
        executor: str = "events",
        namespace: str = "",
        bringup: str | Path | None = None,
    ):
        if not 1 <= domain_id <= 101:
            raise ValueError(f"domain_id must be in 1..101, got {domain_id}")
        from f16_bringup.launcher import check_namespace

        ns = check_namespace(namespace)
        rec = bag_dir is not None
        extra = dict(params or {})
        if rec:
            extra["recorder"] = extra.get("recorder", {}) | {"bag_dir": str(bag_dir)}
        self.specs = plan(scenario, None, record=rec, bringup=bringup, params=extra)
        classes = {"plant": PlantNode, "estimator": EstimatorNode, "controller": ControllerNode,
                   "scenario": ScenarioNode, "recorder": RecorderNode}
        spec = {n: (classes[n], s.file_parameters() | s.overrides) for n, s in self.specs.items()}
        network_safe_env()
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain_id)
        self.nodes, self._stop_rec = {}, False
        self.executor = make_executor(executor, self.ctx)
        self.rec_executor, self._rec_thread = None, None
        try:
            for name, (cls, p) in spec.items():
                self.nodes[name] = cls(
                    context=self.ctx,
                    parameter_overrides=_overrides(p | {"autostart": False}),
                    namespace=ns or None,
                )
                if getattr(cls, "EXECUTOR", None) == "single" and executor != "single":
                    self.rec_executor = make_executor("single", self.ctx)  # its own, in a thread
                    self.rec_executor.add_node(self.nodes[name])
                    self._rec_thread = threading.Thread(target=self._spin_rec, daemon=True)
                else:
                    self.executor.add_node(self.nodes[name])
            try:
                bring_up(self.nodes)        # configure all, activate in order, the plant last
            except BringupError as e:
                raise NodeStartError(str(e)) from None
            if self._rec_thread is not None:
                self._rec_thread.start()
        except Exception:
            self.close()
            raise

    def _spin_rec(self) -> None:
        try:
            while self.ctx.ok() and not self._stop_rec:
                poll_once(self.rec_executor, self.nodes["recorder"])
        except Exception:  # context shut down under the thread
            pass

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
                raise TimeoutError(
                    f"graph did not finish in {timeout_s} s (flight time {self.flight_time_s():.2f} s)"
                )

    def run(self, timeout_s: float = 600.0, hook=None) -> float:
        """Fly to the end; returns the wall time (s)."""
        t0 = time.monotonic()
        self.spin_until(lambda: False, timeout_s, hook)
        t1 = time.monotonic()
        end = t1 + 0.3  # let the last messages reach the recorder
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)
        return t1 - t0

    def close(self) -> None:
        self._stop_rec = True
        if self._rec_thread is not None and self._rec_thread.is_alive():
            self._rec_thread.join(5.0)
        for n in self.nodes.values():
            n.close()
            n.destroy_node()
        self.nodes = {}
        self.executor.shutdown(timeout_sec=1.0)
        if self.ctx.ok():
            rclpy.shutdown(context=self.ctx)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
