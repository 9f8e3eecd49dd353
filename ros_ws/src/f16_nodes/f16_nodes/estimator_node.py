"""The estimator node: rebuilds the sensor sample from the sensor topics at every frame tick of
the plant, steps the AoA estimator (``AoaEstimator``), and publishes the estimate and the AoA
selected for the control law (/estimator/aoa) and the vane health (/diagnostics).

A sensor topic with no message measured within ``max_age_s`` of the tick counts as dropped out:
its channels go to the estimator as NaN (the vane monitor then declares a dropout; the other
channels hold their last good value). The settings come from ``settings_file`` with the
overrides of ``settings`` (a YAML mapping, e.g. the scenario's ``estimator`` block); they are
read when the plant announces its trim, so the scenario node may set them before. The
estimator's compiled kernels are loaded when the node is configured (``f16_plant.warm``).
"""

from __future__ import annotations

import math

import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from f16_estimator.estimator import DEFAULT_ESTIMATOR, AoaEstimator, load_estimator_settings, warm_up
from f16_plant.params import nominal
from f16_plant.transport import MAX_INPUT_AGE_S

from f16_nodes.node_util import LOG_QOS, STREAM_QOS, FrameNode, NodeStartError, declare, main
from f16_nodes.topics import (
    AOA,
    AOA_NAMES,
    DIAGNOSTICS,
    MSG_TYPES,
    SENSOR_TOPICS,
    WIND_FRAME,
    SampleAssembler,
    msg_class,
    stamp,
    typed,
)


class EstimatorNode(FrameNode):
    def __init__(self, **kw):
        super().__init__("estimator", **kw)

    def configure_node(self) -> None:
        declare(self, "settings_file", str(DEFAULT_ESTIMATOR), "estimator settings YAML")
        declare(
            self, "settings", "{}", "YAML mapping of settings overriding the file (e.g. {cz_scale: 1.05})"
        )
        self.max_age_s = declare(
            self, "max_age_s", MAX_INPUT_AGE_S, "older sensor topics count as dropped out (s)", lo=0.0,
            hi=10.0
        )
        self.asm, sensor_qos = SampleAssembler(), self.sensor_qos()
        for t in SENSOR_TOPICS:
            self.create_subscription(
                MSG_TYPES[t.type], t.name, lambda m, n=t.name: self._on_sensor(n, m), sensor_qos
            )
        self.start_frames()
        self.publisher(msg_class(AOA), AOA, STREAM_QOS)
        self.publisher(DiagnosticArray, DIAGNOSTICS, LOG_QOS)
        self.est, self.last_health = None, None
        warm_up()     # load the compiled kernels now, not in the flight's first frames (f16_plant.warm)

    def on_trim(self, tr: dict) -> None:
        try:
            over = yaml.safe_load(self.get_parameter("settings").value) or {}
            settings = load_estimator_settings(self.get_parameter("settings_file").value, **over)
        except (ValueError, TypeError, OSError, yaml.YAMLError) as e:
            raise NodeStartError(f"estimator settings: {e}") from None
        params = nominal().with_weight_factor(tr["weight_factor"]).with_xcg(tr["xcg"])
        self.est = AoaEstimator(settings, tr["frame_s"], params)

    def _on_sensor(self, name: str, msg) -> None:
        bad = self.asm.update(name, msg)
        if bad:
            self.get_logger().error(
                f"{name}: no valid value for {bad} (NaN / Inf): last good value held",
                throttle_duration_sec=1.0,
            )
        self.process()

    def ready(self, tick) -> bool:
        return self.asm.complete(tick)

    def on_frame(self, now: int) -> None:
        o = self.est.step(self.asm.sample(self.asm.stale(now, self.max_age_s)))
        v = (o.alpha_hat_rad, o.alpha_used_rad, o.alpha_model_rad, o.residual_rad, o.vane_failed, o.model_ok,
             o.vane_suspect)
        self.pub(AOA, typed(msg_class(AOA), now, AOA_NAMES, v, WIND_FRAME))
        health = (o.vane_failed, o.vane_suspect, o.cause)
        if health != self.last_health or (now - self.warm_ns) // self.frame_ns % 10 == 0:  # 10 Hz
            self._diagnose(now, o)
            self.last_health = health

    def _diagnose(self, now: int, o) -> None:
        st = DiagnosticStatus(name="f16_estimator: AoA vane", hardware_id="aoa_vane")
        if o.vane_failed:
            st.level = DiagnosticStatus.ERROR
            st.message = (
                f"vane failed ({o.cause}) at t = {self.est.monitor.t_fail:.2f} s: flying the estimate"
            )
        elif o.vane_suspect:
            st.level = DiagnosticStatus.WARN
            st.message = (f"vane suspect: residual {math.degrees(o.residual_rad):.2f} deg over the "
                          f"{math.degrees(self.est.monitor.s.suspect_threshold_rad):.1f} deg threshold, "
                          "not declared: flying the estimate")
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
        d = DiagnosticArray(status=[st])
        d.header.stamp = stamp(now)
        self.pub(DIAGNOSTICS, d)


def run(args=None) -> int:
    return main(EstimatorNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
