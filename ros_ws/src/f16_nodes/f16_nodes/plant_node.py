"""The plant node: owns simulated time. Integrates the trimmed F-16 (``PlantSimulation``), publishes
/clock at every plant step, each sensor topic when its sensor delivers (stamp = measurement time),
and at every control frame the truth state and a frame tick; applies the actuator commands.

``mode`` lockstep: after the frame tick at t it waits for the command stamped t, re-sending /clock
every ``clock_resend_s`` of wall time (rclpy's /clock subscription is best-effort): deterministic
and faster than real time. ``mode`` realtime: paced by the wall clock; a command applies when it
arrives, the last one holds. Faults, settable at run time: ``faults`` (the scenario format, a
YAML list), message loss and added latency on chosen topics. Flight time 0 is ROS time
``WARMUP_S``: the sensors first publish that long at the trim.

A managed node (``ManagedNode``): it starts the flight once it is active and the flight
computer's subscriptions have matched (``ready_subscriptions``); deactivated in lockstep, it holds
the frame it is at (no sim time passes) until it is activated again; in real time the pause is not
flight time.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

from f16_plant.command_ledger import CommandLedger
from f16_plant.input_models import IC_RANGES
from f16_plant.sensors import DEFAULT_CHANNELS
from f16_plant.simulation import WARMUP_S, PlantSimulation
from f16_plant.transport import TransportLink
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from f16_nodes.injection import parse_injection
from f16_nodes.node_util import (
    CLOCK_QOS,
    LATCHED_QOS,
    LOG_QOS,
    REALTIME_TIMER_S,
    STREAM_QOS,
    CountingNode,
    GraphReady,
    NodeStartError,
    WallTiming,
    main,
    realtime_due,
)
from f16_nodes.plant_params import FLIGHT_SETTINGS, declare_plant
from f16_nodes.topics import (
    CLOCK,
    COMMAND,
    COMMAND_NAMES,
    EARTH_FRAME,
    FRAME,
    INJECT,
    MSG_TYPES,
    SENSOR,
    SENSOR_TOPICS,
    TRIM,
    TRIM_NAMES,
    TRUTH,
    TRUTH_NAMES,
    TRUTH_ODOM,
    check_topic_grouping,
    encode,
    frame_tick,
    msg_class,
    ns_of,
    odometry,
    stamp,
    typed,
    values_of,
)

LOCKSTEP_WAIT_LOG_S = 2.0   # a lockstep wait this long (wall s) is logged, once per second


class PlantNode(CountingNode):
    def __init__(self, **kw):
        self.sim, self.done, self.stats_file, self.paused_cmd = None, False, "", False
        self.timing, self.cmds, self.paused_wall = WallTiming(), None, None
        super().__init__("plant", **kw)

    def configure_node(self) -> None:
        p = declare_plant(self)
        self.mode, self.rf, self.faults, self.disp, self.frame_s = p.mode, p.rf, p.faults, p.disp, p.frame_s
        self.handshake = GraphReady(p.ready, publishers=(COMMAND,))
        self.resend_s, self.exit_when_done, self.stats_file = p.resend_s, p.exit_when_done, p.stats_file
        sensor_qos = self.sensor_qos(lockstep=self.mode == "lockstep")
        for t in SENSOR_TOPICS:
            self.publisher(MSG_TYPES[t.type], t.name, sensor_qos)
        self.publisher(Clock, CLOCK, CLOCK_QOS)
        for name, qos in ((FRAME, STREAM_QOS), (TRIM, LATCHED_QOS), (TRUTH, LOG_QOS), (TRUTH_ODOM, LOG_QOS)):
            self.publisher(msg_class(name), name, qos)
        self.create_subscription(msg_class(COMMAND), COMMAND, self._on_command, STREAM_QOS)
        self.create_subscription(String, INJECT, self._on_inject, STREAM_QOS)
        self.sim, self.done, self.warm_ns = None, False, round(WARMUP_S * 1e9)
        self.cmds = CommandLedger(window_ns=10 * round(self.frame_s * 1e9))  # applied / rejected / late
        self.tick_ns, self.tick_wall, self.timing, self.t_wall0 = -1, 0.0, WallTiming(), math.inf
        self.create_timer(REALTIME_TIMER_S if self.mode == "realtime" else self.resend_s, self._on_timer)

    def _on_inject(self, msg: String) -> None:
        try:
            self.faults, self.rf = parse_injection(msg.data, self.faults, self.rf)
        except ValueError as e:
            return self.get_logger().error(f"rejected fault injection {msg.data!r}: {e}")
        if self.sim is not None:
            self.sim.sensors.set_faults(self.faults)
            self.link.settings = dict(self.rf)
        self.get_logger().info(f"fault injection: {len(self.faults)} sensor faults, loss "
                               f"{self.rf['loss_topics'] or '-'}, delay {self.rf['delay_topics'] or '-'}")

    def _ns(self, t_s: float) -> int:
        return round(t_s * 1e9) + self.warm_ns

    def _deliver(self, t_s: float, sensors) -> None:
        """After each sensor update: /clock, then the messages the link releases now."""
        now = self._ns(t_s)
        self.pub(CLOCK, Clock(clock=stamp(now)))
        self.link.offer_update(t_s, now, sensors, self.dt_ns)
        for name, meas_ns, v in self.link.due(now):
            self.pub(name, encode(SENSOR[name], meas_ns, v))

    def _start(self) -> None:
        g = {k: self.get_parameter(k).value for k in FLIGHT_SETTINGS}
        self.ic = {k: g[k] for k in IC_RANGES}
        self.duration_s, self.dt_s = g["duration_s"], g["plant_dt_s"]
        self.dt_ns, self.n_steps = round(self.dt_s * 1e9), int(round(self.duration_s / self.dt_s))
        self.link = TransportLink(self.rf, g["sensor_seed"])
        try:
            check_topic_grouping(DEFAULT_CHANNELS)
            self.sim = PlantSimulation(**self.ic, dt_s=self.dt_s, frame_s=self.frame_s, seed=g["sensor_seed"],
                                       faults=self.faults, noise=g["sensor_noise"], dispersion=self.disp,
                                       on_update=self._deliver)
        except ValueError as e:  # infeasible trim, bad timing
            raise NodeStartError(str(e)) from None
        tr = self.sim.trim
        vals = (*self.ic.values(), tr.alpha_rad, tr.elevator_rad, tr.throttle, tr.qbar_pa, tr.mach, self.dt_s,
                self.frame_s, WARMUP_S, self.duration_s, float(self.mode == "lockstep"))
        self.pub(TRIM, typed(msg_class(TRIM), 0, TRIM_NAMES, vals))
        self.pub(CLOCK, Clock(clock=stamp(self._ns(0.0))))
        self.get_logger().info(f"trimmed: alpha {math.degrees(tr.alpha_rad):.3f} deg, elevator "
                               f"{math.degrees(tr.elevator_rad):.3f} deg, throttle {tr.throttle:.3f}; "
                               f"flying {self.mode}")
        self._frame_tick()

    def _frame_tick(self) -> None:
        sim = self.sim
        if sim.i >= self.n_steps or sim.aborted:
            self.done = True
            self.get_logger().info(f"done at t = {sim.t_s:.2f} s {sim.aborted}; commands {self.cmds.stats()}")
            if self.exit_when_done:
                self.finished = True     # main() exits after this callback, nothing raised through rclpy
            return
        self.tick_ns = self._ns(sim.t_s)
        m = frame_tick(self.tick_ns, self.link.delivered)   # per topic: last stamp released, count
        self.pub(FRAME, m)                 # first: the loop's nodes start on it; the truth is for the log
        self.tick_msg, self.tick_resent = m, 0.0
        self.tick_wall = self.timing.tick()
        self.pub(TRUTH, typed(msg_class(TRUTH), self.tick_ns, TRUTH_NAMES, [*sim.y, *sim.x], EARTH_FRAME))
        self.pub(TRUTH_ODOM, odometry(self.tick_ns, sim.x))

    def _advance_frame(self) -> None:
        for ns, cmd in self.cmds.due(self.tick_ns):  # by the frame they answer
            self.sim.command(round((ns - self.warm_ns) / self.dt_ns) * self.dt_s, cmd)
        for _ in range(self.sim.ratio):
            if not self.sim.advance():
                break
        self._frame_tick()

    def _on_command(self, msg) -> None:
        ns = ns_of(msg.header.stamp)
        params = self.sim.params if self.sim else None
        cmd, why = self.cmds.validate(lambda: values_of(msg), COMMAND_NAMES, params)
        if why:
            self.get_logger().error(f"rejected command stamped {ns * 1e-9:.3f} s: {why}; the last one holds")
        if cmd is None or self.sim is None or self.cmds.ended(self.done):
            return
        if ns == self.tick_ns:             # real time starts when the loop has closed once (first command)
            self.t_wall0 = min(self.t_wall0, self.timing.answered() - (ns - self.warm_ns) * 1e-9)
        if not self.cmds.offer(ns, cmd, self.tick_ns) and self.cmds.dropped:
            self.get_logger().warning(f"dropped {self.cmds.dropped} late commands so far (stamped "
                                      f"{ns * 1e-9:.3f} s at tick {self.tick_ns * 1e-9:.3f} s)",
                                      throttle_duration_sec=1.0)
        if self.mode == "lockstep" and ns == self.tick_ns:
            if self.active:
                self._advance_frame()
            else:
                self.paused_cmd = True        # deactivated: the frame is answered, sim time waits

    def on_deactivate(self, state):
        self.paused_wall = time.monotonic()
        return super().on_deactivate(state)

    def on_active(self) -> None:
        if self.paused_wall is not None:      # real time: the pause is not flight time
            self.t_wall0 += time.monotonic() - self.paused_wall
            self.paused_wall = None
        if self.paused_cmd:
            self.paused_cmd = False
            self._advance_frame()

    def _on_timer(self) -> None:
        if self.done:
            return
        if self.sim is None:
            if self.active and self.handshake.check(self):
                self._start()
            return
        if not self.active:
            return
        if self.mode == "lockstep":
            waited = time.monotonic() - self.tick_wall
            if waited > LOCKSTEP_WAIT_LOG_S:  # wall time only decides whether to say so
                self.get_logger().warning(
                    f"lockstep: frame {(self.tick_ns - self.warm_ns) * 1e-9:.2f} s has waited {waited:.1f} s "
                    f"of wall time for the command on {COMMAND}", throttle_duration_sec=1.0)
            if waited > self.resend_s:
                self.pub(CLOCK, Clock(clock=stamp(self.tick_ns)))
            if waited - self.tick_resent > 0.5:  # for a node that (re)started after the tick
                self.pub(FRAME, self.tick_msg)
                self.tick_resent = waited
            return
        while not self.done and realtime_due(self.t_wall0, (self.tick_ns - self.warm_ns) * 1e-9
                                             + self.frame_s, REALTIME_TIMER_S):
            self._advance_frame()

    def close(self) -> None:
        super().close()
        if self.stats_file and self.cmds is not None:
            stats = self.timing.stats() | self.cmds.stats()
            Path(self.stats_file).write_text(json.dumps(stats, indent=1))


def run(args=None) -> int:
    return main(PlantNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
