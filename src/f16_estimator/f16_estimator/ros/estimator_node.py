"""The estimator node: rebuilds the sensor sample from the sensor topics at every frame tick of
the plant, steps the AoA estimator (``AoaEstimator``), and publishes the estimate and the AoA
selected for the control law (/estimator/aoa) and the vane health (/diagnostics).

A sensor topic with no message measured within ``max_age_s`` of the tick counts as dropped out:
its channels go to the estimator as NaN (the vane monitor then declares a dropout; the other
channels hold their last good value). The settings come from ``settings_file`` with the
overrides of ``settings`` (a YAML mapping, e.g. the scenario's ``estimator`` block); they are
read when the plant announces its trim, so the scenario node may set them before.
"""

from __future__ import annotations

import math

import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from f16_plant.params import nominal
from f16_plant.ros.node_util import LOG_QOS, STREAM_QOS, TICK_QOS, CountingNode, NodeStartError, declare, main
from f16_plant.ros.topics import (
    AOA,
    AOA_NAMES,
    DIAGNOSTICS,
    FRAME,
    MSG_TYPES,
    SENSOR_TOPICS,
    TRIM,
    WIND_FRAME,
    SampleAssembler,
    named,
    ns_of,
    values_of,
)
from f16_plant.transport import MAX_INPUT_AGE_S
from sensor_msgs.msg import JointState

from f16_estimator.estimator import DEFAULT_ESTIMATOR, AoaEstimator, load_estimator_settings


class EstimatorNode(CountingNode):
    def __init__(self, **kw):
        super().__init__("estimator", **kw)
        declare(self, "settings_file", str(DEFAULT_ESTIMATOR), "estimator settings YAML")
        declare(
            self, "settings", "{}", "YAML mapping of settings overriding the file (e.g. {cz_scale: 1.05})"
        )
        self.max_age_s = declare(
            self, "max_age_s", MAX_INPUT_AGE_S, "older sensor topics count as dropped out (s)", lo=0.0,
            hi=10.0
        )
        self.asm = SampleAssembler()
        for t in SENSOR_TOPICS:
            self.create_subscription(
                MSG_TYPES[t.type], t.name, lambda m, n=t.name: self._on_sensor(n, m), STREAM_QOS
            )
        self.create_subscription(JointState, TRIM, self._on_trim, STREAM_QOS)
        self.create_subscription(JointState, FRAME, self._on_frame, TICK_QOS)
        self.publisher(JointState, AOA, STREAM_QOS)
        self.publisher(DiagnosticArray, DIAGNOSTICS, LOG_QOS)
        self.est, self.ticks, self.last_health, self.last_tick = None, [], None, -1

    def _on_trim(self, msg: JointState) -> None:
        tr = values_of(msg)
        try:
            over = yaml.safe_load(self.get_parameter("settings").value) or {}
            settings = load_estimator_settings(self.get_parameter("settings_file").value, **over)
        except (ValueError, TypeError, OSError, yaml.YAMLError) as e:
            raise NodeStartError(f"estimator settings: {e}") from None
        params = nominal().with_weight_factor(tr["weight_factor"]).with_xcg(tr["xcg"])
        self.est = AoaEstimator(settings, tr["frame_s"], params)
        self.warm_ns, self.frame_ns = round(tr["warmup_s"] * 1e9), round(tr["frame_s"] * 1e9)
        self._process()  # ticks that came before the trim

    def _on_sensor(self, name: str, msg) -> None:
        bad = self.asm.update(name, msg)
        if bad:
            self.get_logger().error(
                f"{name}: no valid value for {bad} (NaN / Inf): last good value held",
                throttle_duration_sec=1.0,
            )
        self._process()

    def _on_frame(self, msg: JointState) -> None:
        if ns_of(msg.header.stamp) > self.last_tick:  # a re-sent tick is not a new frame
            self.last_tick = ns_of(msg.header.stamp)
            self.ticks.append(msg)
        self._process()

    def _process(self) -> None:
        while (
            self.est is not None and self.ticks and (self.asm.complete(self.ticks[0]) or len(self.ticks) > 1)
        ):
            tick = self.ticks.pop(0)
            now = ns_of(tick.header.stamp)
            if now < self.warm_ns:  # sensor warm-up before flight time 0
                continue
            sample = self.asm.sample(self.asm.stale(now, self.max_age_s))
            o = self.est.step(sample)
            self.pub(
                AOA,
                named(
                    now,
                    AOA_NAMES,
                    (
                        o.alpha_hat_rad,
                        o.alpha_used_rad,
                        o.alpha_model_rad,
                        o.residual_rad,
                        o.vane_failed,
                        o.model_ok,
                    ),
                    WIND_FRAME,
                ),
            )
            health = (o.vane_failed, o.cause)
            if health != self.last_health or (now - self.warm_ns) // self.frame_ns % 10 == 0:  # 10 Hz
                self._diagnose(tick, o)
                self.last_health = health

    def _diagnose(self, tick: JointState, o) -> None:
        st = DiagnosticStatus(name="f16_estimator: AoA vane", hardware_id="aoa_vane")
        if o.vane_failed:
            st.level = DiagnosticStatus.ERROR
            st.message = (
                f"vane failed ({o.cause}) at t = {self.est.monitor.t_fail:.2f} s: flying the estimate"
            )
        else:
            st.level, st.message = DiagnosticStatus.OK, "vane healthy"
        st.values = [
            KeyValue(key=k, value=f"{v:.4f}")
            for k, v in (
                ("alpha_hat_deg", math.degrees(o.alpha_hat_rad)),
                ("alpha_used_deg", math.degrees(o.alpha_used_rad)),
                ("residual_deg", math.degrees(o.residual_rad)),
            )
        ]
        self.pub(DIAGNOSTICS, DiagnosticArray(header=tick.header, status=[st]))


def run(args=None) -> int:
    return main(EstimatorNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
