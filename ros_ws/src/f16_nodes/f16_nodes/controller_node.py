"""The controller node: the scheduled EMF flight control system (``FlightControlSystem``) at the
plant's frame ticks, on sim time; publishes the actuator commands stamped with the tick they
answer (/fcs/actuator_cmd), the law's status (/fcs/status) and its health (/diagnostics).

Inputs per tick t: the sensor topics (complete up to the tick), /pilot/input stamped t and, with
``use_estimator``, the AoA selected by the estimator (/estimator/aoa) stamped t. In lockstep (the
plant's /plant/trim says so) a frame waits for all of them however long it takes: the plant waits
for the command, so no sim time passes, and nothing measured on the wall clock changes the flight
(a frame still waiting after ``input_timeout_s`` of wall time is logged, naming what it waits
for, and a dead node is the launcher's to report). In realtime mode a frame whose inputs have not
come after ``input_timeout_s`` of wall time goes without them. Failsafe: when a
sensor topic the law needs (the vanes only without the estimator) or the estimator output has
no sample within ``max_age_s`` of the tick, the controller holds the last command and reports
ERROR; when the inputs are back it re-engages bumplessly from the current state and the last
command. A restarted controller engages from the measured elevator and the pilot's throttle.
Refuses to start (exit status 2) on a bad gain schedule or FCS configuration. The law's compiled
kernels are loaded when the node is configured (``f16_plant.warm``).
"""

from __future__ import annotations

import math
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from f16_fcs.fcs import DEFAULT_FCS, FlightControlSystem, PilotInput, load_fcs_config, warm_up
from f16_fcs.longitudinal import GAIN_SCALE_RANGE
from f16_fcs.schedule import DEFAULT_SCHEDULE, load_schedule
from f16_fcs.supervisor import Supervisor, lost_inputs
from f16_plant.transport import MAX_INPUT_AGE_S
from rclpy.clock import Clock, ClockType

from f16_nodes.node_util import LOG_QOS, STREAM_QOS, FrameNode, NodeStartError, declare, main
from f16_nodes.topics import (
    AOA,
    BODY_FRAME,
    COMMAND,
    COMMAND_NAMES,
    DIAGNOSTICS,
    FCS_STATUS,
    MSG_TYPES,
    PILOT,
    SENSOR_TOPICS,
    STATUS_NAMES,
    SampleAssembler,
    msg_class,
    ns_of,
    pilot_values,
    stamp,
    typed,
)


class ControllerNode(FrameNode):
    def __init__(self, **kw):
        super().__init__("controller", **kw)

    def configure_node(self) -> None:
        sched = declare(self, "schedule_file", str(DEFAULT_SCHEDULE), "gain schedule YAML (from f16-design)")
        conf = declare(self, "config_file", str(DEFAULT_FCS), "FCS settings YAML (rate, validity ranges)")
        declare(self, "use_estimator", True, "fly the AoA selected by the estimator, not the vane")
        declare(self, "gain_scale", 1.0, "feedback-gain multiplier (margin tests)", lo=GAIN_SCALE_RANGE[0],
                hi=GAIN_SCALE_RANGE[1])
        self.require_pilot = declare(self, "require_pilot", True, "wait for /pilot/input at every frame")
        self.max_age_s = declare(
            self, "max_age_s", MAX_INPUT_AGE_S, "input older than this at a tick: failsafe (s)", lo=0.0,
            hi=10.0
        )
        self.timeout_s = declare(
            self, "input_timeout_s", 0.5, "realtime: wall time a frame waits for a late input; lockstep: "
            "wall time before a waiting frame is logged (s)", lo=0.01, hi=60.0
        )
        try:
            self.schedule, self.cfg = load_schedule(sched), load_fcs_config(conf)
        except (ValueError, OSError) as e:
            raise NodeStartError(f"{e}") from None
        warm_up(self.schedule, self.cfg)   # the law's compiled kernels now, not in the first frames
        self.asm, sensor_qos = SampleAssembler(), self.sensor_qos()
        for t in SENSOR_TOPICS:
            self.create_subscription(
                MSG_TYPES[t.type], t.name, lambda m, n=t.name: self._on_sensor(n, m), sensor_qos
            )
        self.create_subscription(msg_class(PILOT), PILOT, self._on_pilot, STREAM_QOS)
        self.create_subscription(msg_class(AOA), AOA, self._on_aoa, STREAM_QOS)
        self.start_frames()
        for topic in (COMMAND, FCS_STATUS):
            self.publisher(msg_class(topic), topic, STREAM_QOS)
        self.publisher(DiagnosticArray, DIAGNOSTICS, LOG_QOS)
        self.create_timer(0.05, self._watchdog, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.fcs, self.pilot, self.aoa = None, (-1, None), (-1, math.nan)
        self.failsafe, self.rejected, self.last_diag, self.late_frames = "", 0, None, 0
        self.wait_diag_wall = -math.inf        # wall time of the last waiting-frame diagnostic

    def on_trim(self, trim: dict) -> None:
        if abs(trim["frame_s"] - self.cfg.dt_s) > 1e-12:
            raise NodeStartError(f"the plant's frame {trim['frame_s']} s is not the FCS period "
                                 f"{self.cfg.dt_s} s")
        self.fcs = FlightControlSystem(self.schedule, self.cfg, xcg=trim["xcg"],
                                       weight_factor=trim["weight_factor"])
        self.fcs.lon.gain_scale = self.get_parameter("gain_scale").value
        self.use_est = self.get_parameter("use_estimator").value
        self.lockstep = trim.get("lockstep", 1.0) > 0.5
        self.sup = Supervisor(self.fcs, trim_elevator_rad=trim["elevator_rad"],
                              trim_throttle=trim["throttle"], use_estimator=self.use_est)

    def _reject(self, topic: str, why: str) -> None:
        self.rejected += 1
        self.get_logger().error(
            f"rejected a message on {topic}: {why}; the last good one holds", throttle_duration_sec=1.0
        )

    def _on_sensor(self, name: str, msg) -> None:
        self.asm.update(name, msg)  # invalid values: rejected by the FCS input check
        self.process()

    def _on_pilot(self, msg) -> None:
        try:
            self.pilot = (ns_of(msg.header.stamp), PilotInput.from_values(pilot_values(msg)))
        except ValueError as e:
            return self._reject(PILOT, str(e))
        self.process()

    def _on_aoa(self, msg) -> None:
        a = msg.alpha_used_rad
        if not math.isfinite(a):
            return self._reject(AOA, f"alpha_used_rad = {a!r}")
        self.aoa = (ns_of(msg.header.stamp), a)
        self.process()

    def _missing(self, tick) -> list[str]:
        """The inputs frame ``tick`` still waits for."""
        now = ns_of(tick.header.stamp)
        out = self.asm.missing(tick)
        if self.require_pilot and self.pilot[0] < now:
            out.append(PILOT)
        if self.use_est and self.aoa[0] < now:
            out.append(AOA)
        return out

    def _watchdog(self) -> None:
        if not (self.fcs is not None and self.ticks):
            return
        waited = time.monotonic() - self.ticks[0][1]
        if waited <= self.timeout_s:
            return
        frame_s = ns_of(self.ticks[0][0].header.stamp) * 1e-9
        missing = self._missing(self.ticks[0][0])
        if self.lockstep:        # wall time never changes a lockstep flight: wait, and say so
            why = f"lockstep frame {frame_s:.3f} s has waited {waited:.1f} s of wall time for {missing}"
            self.get_logger().warning(why, throttle_duration_sec=1.0)
            if time.monotonic() - self.wait_diag_wall >= 1.0:
                self.wait_diag_wall = time.monotonic()
                st = DiagnosticStatus(name="f16_fcs: control law", hardware_id="fcs",
                                      level=DiagnosticStatus.WARN, message=why)
                self.pub(DIAGNOSTICS, DiagnosticArray(header=self.ticks[0][0].header, status=[st]))
            return
        self.late_frames += 1
        self.get_logger().warning(
            f"frame {frame_s:.3f} s waited {self.timeout_s} s for {missing}: going without "
            f"({self.late_frames} so far)",
            throttle_duration_sec=2.0,
        )
        self.process(force=True)

    def ready(self, tick) -> bool:
        return not self._missing(tick)

    def on_frame(self, now: int) -> None:
        stale = self.asm.stale(now, self.max_age_s)
        lost = lost_inputs(stale, use_estimator=self.use_est)
        if self.use_est and self.aoa[0] < now - round(self.max_age_s * 1e9):
            lost.append(AOA)
        pilot = self.pilot[1] or PilotInput(throttle=self.trim["throttle"])
        out = self.sup.frame((now - self.warm_ns) * 1e-9, self.asm.sample(stale), lost, pilot, self.aoa[1])
        self.failsafe = out.failsafe
        if out.reengaged:
            self.get_logger().warning(f"engaged at t = {(now - self.warm_ns) * 1e-9:.2f} s")
        r = out.record
        rec = (pilot.nz_cmd_g, math.nan, 0, False, pilot.autothrottle, math.nan, 0, 0) if r is None else (
            r[0], r[1], *r[6:12])
        if rec[2]:
            self.get_logger().error(f"rejected sensor values {self.fcs.status.faulted()}: last good held",
                                    throttle_duration_sec=1.0)
        self.pub(COMMAND, typed(msg_class(COMMAND), now, COMMAND_NAMES, out.command, BODY_FRAME))
        self.pub(FCS_STATUS, typed(msg_class(FCS_STATUS), now, STATUS_NAMES, (*rec, bool(self.failsafe))))
        self._diagnose(now, rec[2])

    def _diagnose(self, now: int, faults: int) -> None:
        ds = DiagnosticStatus
        level = ds.ERROR if self.failsafe else ds.WARN if faults else ds.OK
        msg = self.failsafe or (f"rejected {self.fcs.status.faulted()}" if faults else "engaged")
        if (level, msg) == self.last_diag and (now - self.warm_ns) // self.frame_ns % 10:
            return
        self.last_diag = (level, msg)
        st = DiagnosticStatus(name="f16_fcs: control law", hardware_id="fcs", level=level, message=msg)
        st.values = [KeyValue(key="rejected_messages", value=str(self.rejected))] + [
            KeyValue(key=f"rejected_{k}", value=str(v))
            for k, v in self.fcs.status.rejected_total.items()
            if v
        ]
        d = DiagnosticArray(status=[st])
        d.header.stamp = stamp(now)
        self.pub(DIAGNOSTICS, d)


def run(args=None) -> int:
    return main(ControllerNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
