"""The scenario node: plays a scenario file (``f16_sim.scenario``) on sim time.

At start-up it publishes the scenario's fault injections to the plant (/plant/inject, reliable
and transient local; the plant applies them at their start times), then subscribes to the frame
ticks (the plant waits for that subscription before it starts). At every frame tick it
publishes the pilot inputs (/pilot/input, stamped with the tick): Nz command or stick force,
roll-rate command, throttle (trim + the scenario's), autothrottle. Flight time t is the
runner's ``frame index * (frame / step) * step``, bit for bit. ``graph_settings`` gives the
parameters the other nodes take from the same scenario (the launcher passes them at start).
"""

from __future__ import annotations

import numpy as np
import yaml
from f16_plant.input_models import FaultSpec
from f16_sim.runner import pilot_inputs
from f16_sim.scenario import ScenarioError, load_scenario
from std_msgs.msg import String

from f16_nodes.node_util import STREAM_QOS, FrameNode, NodeStartError, declare, main
from f16_nodes.topics import INJECT, PILOT, msg_class, typed


def graph_settings(sc) -> dict[str, dict]:
    """The parameters each node gets from the scenario ``sc`` (the faults go by /plant/inject)."""
    return {
        "plant": {
            "altitude_m": sc.altitude_m,
            "airspeed_mps": sc.airspeed_mps,
            "gamma_rad": sc.gamma_rad,
            "xcg": sc.xcg,
            "weight_factor": sc.weight_factor,
            "duration_s": sc.duration_s,
            "plant_dt_s": sc.plant_dt_s,
            "sensor_seed": sc.seed,
            "sensor_noise": sc.noise,
            "uncertainty": yaml.safe_dump(sc.uncertainty, default_flow_style=True).strip(),
        },
        "controller": {"use_estimator": sc.estimator is not None, "gain_scale": sc.gain_scale},
        "estimator": {"settings": yaml.safe_dump(sc.estimator or {}, default_flow_style=True).strip()},
    }


def fault_injection(sc) -> str:
    """The scenario's sensor faults and transport faults (message loss, added latency) as the
    YAML text of a /plant/inject message."""
    d = {"faults": [FaultSpec.of(f).model_dump(exclude_none=True) for f in sc.faults]}
    for kind in ("loss", "delay"):
        block = {k[len(kind) + 1:]: v for k, v in sc.transport.items() if k.startswith(kind + "_")}
        if block["topics"]:
            d[kind] = block | {"topics": block["topics"].split(",")}
    return yaml.safe_dump(d, default_flow_style=True).strip()


class ScenarioNode(FrameNode):
    def __init__(self, **kw):
        super().__init__("scenario", **kw)

    def configure_node(self) -> None:
        name = declare(self, "scenario", "sil_default", "scenario file or shipped name (f16-scenario --list)")
        try:
            self.sc = load_scenario(name)
        except ScenarioError as e:
            raise NodeStartError(str(e)) from None
        if self.sc.extra_delay_s:
            raise NodeStartError(
                f"{name}: test.extra_delay_s is an offline-runner hook, not supported in the graph"
            )
        self.publisher(msg_class(PILOT), PILOT, STREAM_QOS)
        self.publisher(String, INJECT, STREAM_QOS)
        self.start_frames()
        self.injected = False

    def on_active(self) -> None:
        if not self.injected:            # once, when the node first acts (a recorder active by then has it)
            self.pub(INJECT, String(data=fault_injection(self.sc)))
            self.get_logger().info(f"scenario {self.sc.name}: {self.sc.description}")
            self.injected = True
        super().on_active()

    def on_trim(self, tr: dict) -> None:
        self.ratio = int(round(tr["frame_s"] / tr["plant_dt_s"]))

    def on_frame(self, now: int) -> None:
        j = round((now - self.warm_ns) / self.frame_ns)
        p = pilot_inputs(self.sc, np.array([j * self.ratio]) * self.sc.plant_dt_s, self.trim["throttle"])(0)
        d = {
            "nz_cmd_g": p.nz_cmd_g,
            "stick_force_n": p.stick_force_n,
            "roll_rate_cmd_rps": p.roll_rate_cmd_rps,
            "throttle": p.throttle,
            "autothrottle": float(p.autothrottle),
            "speed_ref_mps": p.speed_ref_mps,
        }
        d = {k: v for k, v in d.items() if v is not None}
        self.pub(PILOT, typed(msg_class(PILOT), now, d, d.values()))


def run(args=None) -> int:
    return main(ScenarioNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
