"""Helpers shared by the SIL nodes: network-safe start-up, parameters with descriptors, publish
counters, and the ``main`` that spins a node until SIGINT / SIGTERM."""

from __future__ import annotations

import json
import logging
import os
import sys
import time
from collections import Counter
from pathlib import Path

import rclpy
from f16_plant.threads import limit_math_threads
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy._rclpy_pybind11 import RCLError
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.subscription import Subscription
from rclpy.timer import Timer

from f16_nodes.topics import FRAME, TRIM, msg_class, ns_of, values_of


def _profile(reliability: ReliabilityPolicy, durability: DurabilityPolicy, depth: int) -> QoSProfile:
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=reliability,
                      durability=durability)


# Streams: reliable, transient local, depth 10 (issue 12, item 7; was depth 100). Lockstep needs
# every message, so the streams are reliable. The short transient-local history (at most 50 ms
# of a 200 Hz stream) is the frame's inputs for a node that restarts while the plant waits for
# that frame's command: with volatile streams a restarted controller never saw the pending
# frame's samples and the lockstep flight hung (measured, test_controller_killed_and_restarted).
# The plant starts the flight once the recorder and the flight computer have subscribed to each
# stream (ready_subscriptions); the subscribers keep deeper histories (the recorder 1000).
STREAM_QOS = _profile(ReliabilityPolicy.RELIABLE, DurabilityPolicy.TRANSIENT_LOCAL, 10)
# The sensor streams in real-time mode with ``sensor_qos: best_effort``: the sensor-data profile
# (a late sample is dropped, not retransmitted; the law's age check then says so).
SENSOR_BEST_EFFORT_QOS = _profile(ReliabilityPolicy.BEST_EFFORT, DurabilityPolicy.VOLATILE, 10)
SENSOR_QOS_CHOICES = {"reliable": STREAM_QOS, "best_effort": SENSOR_BEST_EFFORT_QOS}
# Latched: the trim the flight starts from (published once; a late or restarted node gets it).
LATCHED_QOS = _profile(ReliabilityPolicy.RELIABLE, DurabilityPolicy.TRANSIENT_LOCAL, 1)
# Frame ticks are taken volatile: a node that (re)starts acts on the ticks from then on only.
# Depth 1000 (10 s of 10 ms frames): in real time a node that stalls (a loaded machine) still
# gets every tick and answers it late, so the plant counts a late command as dropped. At depth 10
# a stall of more than 100 ms overwrote ticks in the reader's history and their commands were
# never sent (measured: 316 and 351 of 400 sent beside three busy loops and in CI).
TICK_QOS = _profile(ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 1000)
LOG_QOS = _profile(ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 100)
# /clock: reliable so the recorder logs every tick; rclpy's time source subscribes best-effort.
CLOCK_QOS = _profile(ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE, 100)


class NodeStartError(RuntimeError):
    """A node cannot start (bad parameter or file); the message says why."""


class FlightDone(Exception):  # noqa: N818 (a control-flow signal, not an error)
    """Raised by code outside a callback when the node has finished its job and should exit.
    Inside a callback set ``CountingNode.finished`` instead: an exception through an rclpy
    callback is logged FATAL to /rosout (and so into the bag) before it reaches ``main``."""


FASTDDS_PROFILE = Path(__file__).resolve().parent / "fastdds_loopback.xml"


def network_safe_env(env: dict | None = None) -> dict:
    """Loopback-only discovery and transport unless the caller chose otherwise (the project
    rule): ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and the UDP-on-127.0.0.1 Fast DDS profile, in
    ``env`` (default: this process's environment, before rclpy.init)."""
    env = os.environ if env is None else env
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    env.setdefault("FASTRTPS_DEFAULT_PROFILES_FILE", str(FASTDDS_PROFILE))
    return env


REALTIME_TIMER_S = 0.002     # real-time mode: the period of the plant's frame timer (wall s)


def realtime_due(t_wall0: float, flight_s: float, horizon_s: float) -> bool:
    """Real-time mode only: whether the frame that ends at flight time ``flight_s`` (s; its wall
    deadline is ``t_wall0 + flight_s``, monotonic s) is due. A deadline within ``horizon_s`` is
    slept to first, so the tick leaves on time instead of up to a timer period late."""
    wait = t_wall0 + flight_s - time.monotonic()
    if 0.0 < wait <= horizon_s:
        time.sleep(wait)
    return time.monotonic() >= t_wall0 + flight_s


def declare(
    node: Node,
    name: str,
    default,
    description: str,
    *,
    lo: float | None = None,
    hi: float | None = None,
    read_only: bool = True,
):
    """Declare a parameter with its descriptor (type from ``default``, optional range); return its
    value. Read-only unless ``read_only=False``: every parameter of this graph is start-only
    (launch-time overrides apply; a set-parameter request mid-flight is refused), run-time fault
    injection goes through /plant/inject."""
    if node.has_parameter(name):         # declared by an earlier configure (lifecycle: cleanup, configure)
        return node.get_parameter(name).value
    d = ParameterDescriptor(description=description, read_only=read_only)
    if lo is not None and isinstance(default, float):
        d.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
    elif lo is not None and isinstance(default, int) and not isinstance(default, bool):
        d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]
    return node.declare_parameter(name, default, d).value


GLOBAL_TOPICS = frozenset({"/rosout", "/parameter_events"})


def relative(topic: str) -> str:
    """The flight topic ``topic`` ("/sensors/imu", the canonical name the code and the README use)
    as a name relative to the node's namespace ("sensors/imu"), so a graph launched under a
    namespace (``f16-sil --namespace``) keeps all its topics, /clock included, to itself; the
    ROS-wide /rosout and /parameter_events stay absolute. In the root namespace nothing changes."""
    return topic if topic in GLOBAL_TOPICS or not topic.startswith("/") else topic[1:]


def flight_topic(name: str, namespace: str) -> str | None:
    """The canonical flight name of the fully qualified ``name`` in a graph under ``namespace``
    ("/a/sensors/imu" under "/a": "/sensors/imu"); global topics unchanged; None when the topic
    belongs to another namespace."""
    if name in GLOBAL_TOPICS:
        return name
    ns = namespace.rstrip("/")
    if not ns:
        return name
    return name[len(ns):] if name.startswith(ns + "/") else None


def subscribed(node: Node, topic: str, who: str) -> bool:
    """Whether ``topic`` (canonical name) has its subscribers in ``node``'s namespace: ``who`` a
    count, or node names joined by '+'."""
    if who.isdigit():
        return node.count_subscribers(relative(topic)) >= int(who)
    subs = node.get_subscriptions_info_by_topic(relative(topic))
    return set(who.split("+")) <= {i.node_name for i in subs if i.node_namespace == node.get_namespace()}


class GraphReady:
    """A start-up handshake on the ROS graph: ready once every ``topic:who`` of ``spec``
    (comma-separated, ``subscribed``) has its subscribers and every topic of ``publishers`` a
    publisher, then ``settle_s`` of wall time for the endpoint matching to settle."""

    def __init__(self, spec: str, publishers: tuple[str, ...] = (), settle_s: float = 0.3):
        self.wants = [s.rsplit(":", 1) for s in spec.split(",") if s]
        self.publishers, self.settle_s, self.since = publishers, settle_s, None

    def check(self, node: Node) -> bool:
        if self.since is None and all(subscribed(node, t, who) for t, who in self.wants) and all(
                node.count_publishers(relative(p)) for p in self.publishers):
            self.since = time.monotonic()
        return self.since is not None and time.monotonic() - self.since > self.settle_s


class WallTiming:
    """Wall-clock statistics of a flight (reported, never acted on in lockstep): the frame ticks'
    times and each tick-to-command latency (``timing_stats``)."""

    def __init__(self):
        self.ticks: list[float] = []
        self.latencies_s: list[float] = []

    def tick(self) -> float:
        self.ticks.append(time.monotonic())
        return self.ticks[-1]

    def answered(self) -> float:
        """The command of the last tick arrived; returns the wall time it did (monotonic s)."""
        now = time.monotonic()
        self.latencies_s.append(now - self.ticks[-1])
        return now

    def stats(self) -> dict:
        return timing_stats(self.ticks, self.latencies_s)


def pin_process(cpus: str) -> None:
    """Run every thread of this process (DDS's too; later ones inherit it) on the CPUs ``cpus``
    lists ("0", "1,2"; empty: leave it). ``NodeStartError`` for a CPU this process may not use."""
    if not cpus.strip():
        return
    try:
        want = {int(c) for c in cpus.split(",")}
    except ValueError:
        raise NodeStartError(f"parameter cpu_affinity must be CPU numbers like '0' or '1,2', "
                             f"got {cpus!r}") from None
    allowed = os.sched_getaffinity(0)
    if not want <= allowed:
        raise NodeStartError(f"parameter cpu_affinity {cpus!r}: CPU(s) {sorted(want - allowed)} not "
                             f"available (this process may use {sorted(allowed)})")
    for tid in os.listdir("/proc/self/task"):
        try:
            os.sched_setaffinity(int(tid), want)
        except OSError:          # a thread that ended meanwhile
            pass


class ManagedNode(LifecycleNode):
    """A managed (lifecycle) node of the flight graph (issue 12, item 8). ``configure_node()``
    (the subclass's set-up: parameters, files, publishers, subscriptions, timers) runs in the
    *configure* transition; a ``NodeStartError`` there fails it, with the reason in
    ``start_error``. *activate* sets ``active`` (the node acts on its inputs: ``on_active()``),
    *deactivate* clears it, *cleanup* destroys what ``configure_node`` created, *shutdown* ends
    the process (``finished``). With the ``autostart`` parameter (default true, so ``ros2 run``
    and the launch file fly as before) the constructor configures and activates the node and a
    failed configure raises ``NodeStartError``; ``f16-sil`` and the in-process graph pass false
    and drive the transitions in order (``f16_bringup.lifecycle``): every node configured, the
    flight computer's nodes and the recorder active, then the plant, which starts the flight."""

    def __init__(self, name: str, **kw):
        super().__init__(name, **kw)
        self.active, self.finished, self.start_error = False, False, ""
        self._created: list | None = None       # entities created by configure_node (for cleanup)
        self.autostart = declare(self, "autostart", True, "configure and activate at start (false: a "
                                 "lifecycle manager does, e.g. f16-sil)")
        if self.autostart and not self.start():
            raise NodeStartError(self.start_error)

    def configure_node(self) -> None:
        """Declare the parameters, load the files, create the publishers, subscriptions, timers."""

    def on_active(self) -> None:
        """The node became active."""

    def _track(self, entity):
        if getattr(self, "_created", None) is not None:     # (rclpy's own, in Node.__init__: not tracked)
            self._created.append(entity)
        return entity

    def create_publisher(self, *args, **kw):
        return self._track(super().create_publisher(*args, **kw))

    def create_subscription(self, *args, **kw):
        return self._track(super().create_subscription(*args, **kw))

    def create_timer(self, *args, **kw):
        return self._track(super().create_timer(*args, **kw))

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._created = []
        try:
            pin_process(declare(self, "cpu_affinity", "", "CPUs this process runs on, e.g. '0' or '1,2' "
                                "(empty: any; f16-sil sets them in real-time mode)"))
            self.configure_node()
            check_overrides(self)
        except (NodeStartError, InvalidParameterTypeException, InvalidParameterValueException) as e:
            self.start_error = " ".join(str(e).split())
            if not self.autostart:          # (autostart: the constructor raises it, ``main`` prints it)
                self.get_logger().error(f"refusing to start: {self.start_error}")
            self._destroy_created()
            self.finished = True            # the process ends (status 2): nothing can fly it
            return TransitionCallbackReturn.FAILURE
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = True
        self.on_active()
        return TransitionCallbackReturn.SUCCESS

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        return TransitionCallbackReturn.SUCCESS

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._destroy_created()
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active, self.finished = False, True
        return TransitionCallbackReturn.SUCCESS

    def _destroy_created(self) -> None:
        for e in reversed(self._created or []):
            if isinstance(e, Publisher):
                self.destroy_publisher(e)
            elif isinstance(e, Subscription):
                self.destroy_subscription(e)
            elif isinstance(e, Timer):
                self.destroy_timer(e)
        self._created = None

    def lifecycle_state(self) -> str:
        """'unconfigured', 'inactive', 'active' or 'finalized'."""
        return self._state_machine.current_state[1]

    def start(self) -> bool:
        """Configure and activate (``autostart``); False (``start_error`` says why) if configure failed."""
        if self.trigger_configure() != TransitionCallbackReturn.SUCCESS:
            return False
        return self.trigger_activate() == TransitionCallbackReturn.SUCCESS


class CountingNode(ManagedNode):
    """A managed node of the flight graph: its topics are namespace-relative (``relative``; the
    sim-time /clock subscription too), and it counts what it publishes per canonical topic name
    (``published``), written to the JSON file of its ``counts_file`` parameter when it closes."""

    def create_publisher(self, msg_type, topic, *args, **kw):
        return super().create_publisher(msg_type, relative(topic), *args, **kw)

    def create_subscription(self, msg_type, topic, *args, **kw):
        return super().create_subscription(msg_type, relative(topic), *args, **kw)

    def __init__(self, name: str, **kw):
        self.published: Counter = Counter()
        self._pubs: dict = {}
        self._counts_file = ""
        super().__init__(name, **kw)

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._counts_file = declare(
            self, "counts_file", "", "JSON file for the per-topic publish counts at exit"
        )
        return super().on_configure(state)

    def sensor_qos(self, lockstep: bool = False) -> QoSProfile:
        """The QoS of the /sensors/* streams, from the ``sensor_qos`` parameter (reliable |
        best_effort; best_effort in real-time mode only: the plant passes ``lockstep``, and
        ``f16_bringup.bringup.plan`` checks before any node starts)."""
        name = declare(self, "sensor_qos", "reliable", "QoS of the /sensors/* streams: reliable | "
                       "best_effort (real-time mode only)")
        if name not in SENSOR_QOS_CHOICES:
            raise NodeStartError(f"parameter sensor_qos must be one of {list(SENSOR_QOS_CHOICES)}, "
                                 f"got {name!r}")
        if lockstep and name != "reliable":
            raise NodeStartError("sensor_qos best_effort is for real-time mode: lockstep needs every sample")
        return SENSOR_QOS_CHOICES[name]

    def publisher(self, msg_type, topic: str, qos):
        self._pubs[topic] = self.create_publisher(msg_type, topic, qos)
        return self._pubs[topic]

    def pub(self, topic: str, msg) -> None:
        try:
            self._pubs[topic].publish(msg)
        except RCLError:
            if self.context.ok():
                raise
            return          # a signal shut the context down mid-callback: the node is ending, not failing
        self.published[topic] += 1

    def close(self) -> None:
        if self._counts_file:
            Path(self._counts_file).parent.mkdir(parents=True, exist_ok=True)
            Path(self._counts_file).write_text(json.dumps(dict(self.published), indent=1, sort_keys=True))


class FrameNode(CountingNode):
    """The frame-tick protocol of the flight computer's nodes (estimator, controller, scenario):
    /plant/trim (latched, once) gives the timing (``on_trim(trim)``, then ``warm_ns``,
    ``frame_ns`` and ``trim`` are set); each /plant/frame tick (a re-sent one is not a new frame)
    waits in ``ticks`` with its wall arrival time until ``ready(tick)`` or a later tick has come,
    then ``on_frame(now_ns)`` runs for the ticks at or after flight time 0 (not the sensor
    warm-up). Call ``start_frames()`` at the end of ``__init__``, after the node's own
    subscriptions; call ``process()`` when an input arrives."""

    def start_frames(self) -> None:
        self.trim, self.ticks, self.last_tick = None, [], -1
        self.create_subscription(msg_class(TRIM), TRIM, self._trim_cb, LATCHED_QOS)
        self.create_subscription(msg_class(FRAME), FRAME, self._frame_cb, TICK_QOS)

    def _trim_cb(self, msg) -> None:
        tr = values_of(msg)
        self.warm_ns, self.frame_ns = round(tr["warmup_s"] * 1e9), round(tr["frame_s"] * 1e9)
        self.on_trim(tr)
        self.trim = tr
        self.process()                  # the ticks that came before the trim

    def _frame_cb(self, msg) -> None:
        if ns_of(msg.header.stamp) > self.last_tick:
            self.last_tick = ns_of(msg.header.stamp)
            self.ticks.append((msg, time.monotonic()))
        self.process()

    def process(self, force: bool = False) -> None:
        """Run every queued frame whose inputs are complete (``force``: the first one anyway)."""
        while self.active and self.trim is not None and self.ticks:
            tick = self.ticks[0][0]
            if not (force or len(self.ticks) > 1 or self.ready(tick)):
                return
            self.ticks.pop(0)
            force = False
            now = ns_of(tick.header.stamp)
            if now >= self.warm_ns:
                self.on_frame(now)

    def on_active(self) -> None:
        self.process()                  # the ticks that came while the node was inactive

    def on_trim(self, trim: dict) -> None:
        """The plant's trim and timing (``TRIM_NAMES``) arrived: set the node up."""

    def ready(self, tick) -> bool:
        """Whether the inputs of frame ``tick`` are complete."""
        return True

    def on_frame(self, now_ns: int) -> None:
        raise NotImplementedError


def check_overrides(node: Node) -> None:
    """Refuse a parameter given at launch (``--params-file``, ``-p``) that the node does not
    declare: rclpy keeps such an override silently unused, so a misspelt key would fly the
    default. Types and ranges of the declared ones are rclpy's (``declare``)."""
    unknown = sorted(set(node._parameter_overrides) - set(node._parameters))
    if unknown:
        raise NodeStartError(f"unknown parameter(s) {unknown} for node '{node.get_name()}'; it declares "
                             f"{sorted(node._parameters)}")


def timing_stats(wall_ticks: list[float], latencies_s: list[float]) -> dict:
    """Frame-tick intervals and tick-to-command latencies (wall s): median, p99, max."""
    import numpy as np

    out = {
        "frames": len(wall_ticks),
        "wall_s": wall_ticks[-1] - wall_ticks[0] if wall_ticks else float("nan"),
    }
    for name, x in (("frame_interval", np.diff(wall_ticks)), ("command_latency", np.asarray(latencies_s))):
        for k, v in (("median", 50), ("p99", 99), ("max", 100)):
            out[f"{name}_{k}_s"] = float(np.percentile(x, v)) if len(x) else float("nan")
    return out


def make_executor(kind: str, context=None):
    """'events' (rclpy.experimental.EventsExecutor: callbacks in arrival order, about half the
    CPU) or 'single' (SingleThreadedExecutor)."""
    if kind == "events":
        from rclpy.experimental import EventsExecutor

        return EventsExecutor(context=context)
    if kind == "single":
        return SingleThreadedExecutor(context=context)
    raise ValueError(f"executor must be 'events' or 'single', got {kind!r}")


def poll_once(executor, node) -> None:
    """One pass of a polling node (the recorder): a non-blocking spin (its timers and services),
    then ``node.drain()`` takes every queued message, then ``node.DRAIN_PERIOD_S`` of sleep."""
    executor.spin_once(timeout_sec=0.0)
    node.drain()
    time.sleep(node.DRAIN_PERIOD_S)


# set by f16-sil (``f16_bringup.launcher.SilLaunch.start``): the process imports its modules, then
# waits for "go" on stdin before it creates its node; anything else (the launcher found another
# flight in the domain, or ended) ends it with status 0, no node created. The imports of the five
# processes (about 5 s on 2 cores) then overlap the launcher's 4 s search of the domain.
START_GATE_ENV = "F16_START_GATE"


def wait_for_the_gate() -> bool:
    """True at once without ``START_GATE_ENV``; else whether the launcher said "go"."""
    if os.environ.pop(START_GATE_ENV, "") != "1":
        return True
    try:
        return sys.stdin.readline().strip() == "go"
    except (KeyboardInterrupt, OSError):
        return False


def main(node_cls, args=None) -> int:
    """Run ``node_cls()`` (a ``ManagedNode``: configured and activated here with ``autostart``,
    else by a lifecycle manager) until SIGINT / SIGTERM, ``node.finished`` (a shutdown transition
    too) or ``FlightDone`` on the executor named by the class attribute ``EXECUTOR`` or
    $F16_ROS_EXECUTOR ('events', the default, or 'single'); a failed configure
    (``NodeStartError``) is printed and exits with status 2. Ends the process (``os._exit``) once
    the node is closed: call it only as a process's entry point."""
    argv = sys.argv[1:] if args is None else list(args)
    if {"-h", "--help"} & set(argv[: argv.index("--ros-args")] if "--ros-args" in argv else argv):
        doc = sys.modules[node_cls.__module__].__doc__ or ""
        print(
            f"{doc.strip()}\n\nusage: {Path(sys.argv[0]).name} [--ros-args --params-file FILE -p NAME:=VALUE "
            f"-r FROM:=TO ...]\nparameters: f16_bringup/config/params/*.yaml (one file per node) lists "
            "them with comments"
        )
        return 0
    if not wait_for_the_gate():
        os._exit(0)
    network_safe_env()
    limit_math_threads()
    if "ROS_DOMAIN_ID" not in os.environ:
        print(
            "warning: ROS_DOMAIN_ID is not set (domain 0); the project's launcher sets one", file=sys.stderr
        )
    node = None
    code = 0
    try:
        rclpy.init(args=args)
    except RCLError as e:                    # e.g. a malformed --params-file: rcl's own message
        print(f"[{node_cls.__name__}] refusing to start: {str(e).splitlines()[0]}", file=sys.stderr)
        sys.stderr.flush()
        os._exit(2)
    try:
        node = node_cls()
        ex = make_executor(
            getattr(node_cls, "EXECUTOR", None) or os.environ.get("F16_ROS_EXECUTOR", "events")
        )
        ex.add_node(node)
        polls = hasattr(node, "drain")           # a node that takes its queued messages itself
        while rclpy.ok() and not getattr(node, "finished", False):  # (EventsExecutor.spin(): none served)
            if polls:
                poll_once(ex, node)
            else:
                ex.spin_once(timeout_sec=0.1)
        if node.start_error:
            raise NodeStartError(node.start_error)
    except (NodeStartError, InvalidParameterTypeException, InvalidParameterValueException) as e:
        print(f"[{node_cls.__name__}] refusing to start: {' '.join(str(e).split())}", file=sys.stderr)
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException, FlightDone):
        pass
    finally:
        if node is not None:
            node.close()
            node.destroy_node()
        rclpy.try_shutdown()
    # The node is closed (bag and counts written, logs flushed below): skip the interpreter's
    # finalisation, measured at ~0.9 s of module and DDS teardown per node, so the nodes of a
    # terminated launcher are gone within ~0.2 s (issue 13) instead of ~1 s.
    sys.stdout.flush()
    sys.stderr.flush()
    logging.shutdown()
    os._exit(code)
