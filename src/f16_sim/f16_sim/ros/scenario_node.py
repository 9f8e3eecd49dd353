"""The scenario node: plays a scenario file (``f16_sim.scenario``) on sim time.

Before the flight it configures the graph through the nodes' parameter services: the plant gets
the scenario's initial condition, duration, step, sensor seed / noise and its fault injections
(the plant applies them at their start times); the controller whether it flies the estimator;
the estimator the scenario's settings. Only then does it subscribe to the frame ticks, so the
plant (which waits for that subscription) cannot start before. At every frame tick it publishes
the pilot inputs (/pilot/input, stamped with the tick): Nz command or stick force, roll-rate
command, throttle (trim + the scenario's), autothrottle. Flight time t is the runner's
``frame index * frame / step * step``, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np
import yaml
from f16_plant.ros.node_util import CountingNode, NodeStartError, declare, main
from f16_plant.ros.topics import FRAME, PILOT, STREAM_QOS, TRIM, named, ns_of, values_of
from rcl_interfaces.srv import SetParameters
from rclpy.clock import Clock, ClockType
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState

from f16_sim.runner import pilot_inputs
from f16_sim.scenario import ScenarioError, load_scenario


def graph_settings(sc) -> dict[str, dict]:
    """The parameters each node gets from the scenario ``sc``."""
    faults = [{"channel": f.channel, "kind": f.kind, "start_s": f.start_s, "value": f.value}
              | ({} if math.isinf(f.duration_s) else {"duration_s": f.duration_s}) for f in sc.faults]
    return {
        "plant": {"altitude_m": sc.altitude_m, "airspeed_mps": sc.airspeed_mps, "gamma_rad": sc.gamma_rad,
                  "xcg": sc.xcg, "weight_factor": sc.weight_factor, "duration_s": sc.duration_s,
                  "plant_dt_s": sc.plant_dt_s, "sensor_seed": sc.seed, "sensor_noise": sc.noise,
                  "faults": yaml.safe_dump(faults, default_flow_style=True).strip()},
        "controller": {"use_estimator": sc.estimator is not None, "gain_scale": sc.gain_scale},
        "estimator": {"settings": yaml.safe_dump(sc.estimator or {}, default_flow_style=True).strip()},
    }


class ScenarioNode(CountingNode):
    def __init__(self, **kw):
        super().__init__("scenario", **kw)
        name = declare(self, "scenario", "sil_default", "scenario file or shipped name (f16-scenario --list)")
        self.configure = declare(self, "configure_graph", True, "set the plant / controller / estimator "
                                 "parameters from the scenario before the flight")
        try:
            self.sc = load_scenario(name)
        except ScenarioError as e:
            raise NodeStartError(str(e)) from None
        if self.sc.extra_delay_s:
            raise NodeStartError(f"{name}: test.extra_delay_s is an offline-runner hook, not supported in the graph")
        self.publisher(JointState, PILOT, STREAM_QOS)
        self.create_subscription(JointState, TRIM, self._on_trim, STREAM_QOS)
        self.todo = dict(graph_settings(self.sc)) if self.configure else {}
        self.param_clients = {n: self.create_client(SetParameters, f"/{n}/set_parameters") for n in self.todo}
        self.trim, self.frame_sub, self.sent = None, None, set()
        self.timer = self.create_timer(0.1, self._configure_step, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"scenario {self.sc.name}: {self.sc.description}")

    def _configure_step(self) -> None:
        for n, values in self.todo.items():
            if n in self.sent or not self.param_clients[n].service_is_ready():
                continue
            self.sent.add(n)
            req = SetParameters.Request(parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
            self.param_clients[n].call_async(req).add_done_callback(lambda f, n=n: self._configured(n, f))
        if not self.todo and self.frame_sub is None:
            self.timer.cancel()
            self.frame_sub = self.create_subscription(JointState, FRAME, self._on_frame, STREAM_QOS)

    def _configured(self, node: str, future) -> None:
        bad = [r.reason for r in future.result().results if not r.successful]
        if bad:
            self.get_logger().fatal(f"/{node} refused the scenario's parameters: {bad}; the flight cannot start")
            return
        del self.todo[node]
        self._configure_step()

    def _on_trim(self, msg: JointState) -> None:
        tr = values_of(msg)
        self.trim = tr
        self.warm_ns, self.frame_ns = round(tr["warmup_s"] * 1e9), round(tr["frame_s"] * 1e9)
        self.ratio = int(round(tr["frame_s"] / tr["plant_dt_s"]))

    def _on_frame(self, msg: JointState) -> None:
        now = ns_of(msg.header.stamp)
        if self.trim is None or now < self.warm_ns:
            return
        j = round((now - self.warm_ns) / self.frame_ns)
        p = pilot_inputs(self.sc, np.array([j * self.ratio]) * self.sc.plant_dt_s, self.trim["throttle"])(0)
        d = {"nz_cmd_g": p.nz_cmd_g, "stick_force_n": p.stick_force_n, "roll_rate_cmd_rps": p.roll_rate_cmd_rps,
             "throttle": p.throttle, "autothrottle": float(p.autothrottle), "speed_ref_mps": p.speed_ref_mps}
        d = {k: v for k, v in d.items() if v is not None}
        self.pub(PILOT, named(now, d, d.values()))


def run(args=None) -> int:
    return main(ScenarioNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
