"""The rclpy floor of the lockstep graph (issue 12, item 2): a skeleton of the five-process graph
that computes nothing, so its real-time factor bounds what any node code can reach on this
machine with rclpy, the EventsExecutor and Fast DDS (loopback + SHM, as the graph).

Each frame: the plant publishes its frame's messages and the frame tick, the estimator answers
the tick with one message, the scenario with one, and the controller, once it has the frame's
sensor messages, the estimate and the pilot input, publishes the command (and, in the graph's
pattern, a status); the plant waits for the command, then starts the next frame. Payloads are
``std_msgs/Float64MultiArray`` of the real messages' sizes (the frame index in ``data[0]``), so
the floor has no message-construction cost of the graph's own code. Patterns:

- ``graph``: the messages of the SIL graph per 10 ms frame (``f16_nodes.topics``): 8 sensor
  messages (the 200 Hz IMU twice), 2 /clock, the tick, truth state and odometry from the
  plant; AoA estimate, pilot input, command and status: 17 messages.
- ``bundled``: one sensor frame (every sample of the frame and the tick), the truth state, the
  AoA estimate, the pilot input, and one command carrying the status: 5 messages.

The recorder (optional) takes every message serialized (``raw=True``), as ``f16_bringup``'s.
Prints frames per wall second and the real-time factor at 100 Hz; asserts nothing.
Run: .venv/bin/python bench/bench_ros_floor.py [--frames 3000] [--repeat 2]"""

from __future__ import annotations

import argparse
import os
import random
import subprocess
import sys
import time

FRAME_S = 0.01
# (topic, payload float64s, subscribers among estimator / controller / scenario)
PATTERNS = {
    "graph": {
        "plant": [("imu_a", 17, "ec"), ("imu_b", 17, "ec"), ("attitude", 5, "ec"), ("ps", 4, "ec"),
                  ("qbar", 4, "ec"), ("air_data", 5, "ec"), ("vanes", 4, "ec"), ("surfaces", 4, "ec"),
                  ("clock_a", 2, ""), ("clock_b", 2, ""), ("truth", 47, ""), ("odom", 50, "")],
        "tick": ("frame", 24, "ecs"),
        "estimator": [("aoa", 9, "c")],
        "scenario": [("pilot", 8, "c")],
        "controller": [("cmd", 6, "p"), ("status", 11, "")],
    },
    "bundled": {
        "plant": [("truth", 47, "")],
        "tick": ("sensor_frame", 40, "ecs"),
        "estimator": [("aoa", 9, "c")],
        "scenario": [("pilot", 8, "c")],
        "controller": [("cmd", 16, "p")],
    },
}
ROLES = ("estimator", "controller", "scenario")


def topics(pattern: str) -> list[tuple[str, int, str, str]]:
    """(topic, size, publisher role, subscriber role letters) of every message of a frame."""
    p = PATTERNS[pattern]
    tick, size, subs = p["tick"]
    out = [(n, k, "plant", s) for n, k, s in p["plant"]] + [(tick, size, "plant", subs)]
    for role in ROLES:
        out += [(n, k, role, s) for n, k, s in p[role]]
    return out


class Role:
    """One skeleton node's publishers and subscriptions on ``node`` (a role of the graph)."""

    def __init__(self, node, role: str, pattern: str, frames: int, record: bool, raw: bool):
        import struct

        from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rclpy.serialization import serialize_message
        from std_msgs.msg import Float64MultiArray

        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)
        self.node, self.role, self.frames, self.record, self.raw = node, role, frames, record, raw
        self.tps = topics(pattern)
        self.tick = PATTERNS[pattern]["tick"][0]
        own = [(n, k) for n, k, who, _ in self.tps if who == role]
        self.pubs = {n: node.create_publisher(Float64MultiArray, n, qos) for n, _ in own}
        self.msgs = msgs = {n: Float64MultiArray(data=[0.0] * k) for n, k in own}
        # raw: serialized publish and take (CDR bytes; the frame index patched in at data[0])
        self.at = serialize_message(Float64MultiArray(data=[1234.5678])).index(struct.pack("<d", 1234.5678))
        self.buf = {n: bytearray(serialize_message(m)) for n, m in msgs.items()}
        self.got, self.done, self.count, self.cmd = {}, False, 0, -1
        if role == "recorder":
            for n, _, _, _ in self.tps:
                node.create_subscription(Float64MultiArray, n, self._count, qos, raw=True)
        elif role == "plant":
            node.create_subscription(Float64MultiArray, "cmd", self._on_cmd, qos, raw=raw)
        else:
            self.needs = {n for n, _, _, subs in self.tps if role[0] in subs}
            for n in self.needs:
                node.create_subscription(Float64MultiArray, n, self._on_msg(n), qos, raw=raw)

    def index_of(self, m) -> int:
        import struct

        return int(struct.unpack_from("<d", m, self.at)[0]) if self.raw else int(m.data[0])

    def publish(self, names, i: int) -> None:
        import struct

        for n in names:
            if self.raw:
                struct.pack_into("<d", self.buf[n], self.at, float(i))
                self.pubs[n].publish(bytes(self.buf[n]))
            else:
                self.msgs[n].data[0] = float(i)
                self.pubs[n].publish(self.msgs[n])

    def _count(self, _b) -> None:
        self.count += 1

    def _on_cmd(self, m) -> None:
        self.cmd = self.index_of(m)

    def _on_msg(self, name):
        def cb(m):
            i = self.index_of(m)
            self.got.setdefault(i, set()).add(name)
            if self.got[i] >= self.needs:
                del self.got[i]
                self.publish(list(self.pubs), i)
                self.done = self.done or i == self.frames - 1
        return cb

    def matched(self) -> bool:
        """(plant) every subscriber of the plant's topics and the command's publisher are there."""
        want = {n: sum(c in "ecs" for c in subs) + self.record
                for n, _, who, subs in self.tps if who == "plant"}
        return all(self.node.count_subscribers(n) >= w for n, w in want.items()) and bool(
            self.node.count_publishers("cmd"))

    def fly(self, ex) -> float:
        """(plant) match, settle, then fly every frame in lockstep; returns the wall time (s)."""
        t0 = time.monotonic()
        while not self.matched():
            ex.spin_once(timeout_sec=0.05)
            if time.monotonic() - t0 > 60:
                raise SystemExit("floor: the graph did not match in 60 s")
        t1 = time.monotonic() + 1.0                  # the endpoint matching's settling
        while time.monotonic() < t1:
            ex.spin_once(timeout_sec=0.05)
        plant_topics = [n for n, _, who, _ in self.tps if who == "plant" and n != self.tick]
        t0 = time.monotonic()
        for i in range(self.frames):
            self.publish(plant_topics, i)
            self.publish([self.tick], i)
            while self.cmd < i:
                ex.spin_once(timeout_sec=1.0)
        return time.monotonic() - t0


def node_main(role: str, pattern: str, frames: int, tag: str, record: bool, raw: bool) -> None:
    """One role in its own process (the multi-process graph)."""
    import rclpy
    from rclpy.experimental import EventsExecutor

    rclpy.init()
    node = rclpy.create_node(f"floor_{role}")
    ex = EventsExecutor()
    ex.add_node(node)
    r = Role(node, role, pattern, frames, record, raw)
    if role == "plant":
        wall = r.fly(ex)
        print(f"wall {wall:.6f}", flush=True)
        open(tag + ".done", "w").close()
        return
    t_end = None
    while rclpy.ok() and not r.done:
        ex.spin_once(timeout_sec=0.5)
        if role == "recorder" and os.path.exists(tag + ".done"):
            t_end = t_end or time.monotonic()
            r.done = time.monotonic() - t_end > 2.0 or r.count >= frames * len(r.tps)
    time.sleep(0.5)


def inprocess(pattern: str, frames: int, record: bool, raw: bool) -> float:
    """Every role as a node of one process on one EventsExecutor (the in-process graph); frames
    per wall second."""
    import rclpy
    from f16_nodes.node_util import network_safe_env
    from rclpy.experimental import EventsExecutor

    network_safe_env()
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=random.randint(1, 101))
    ex = EventsExecutor(context=ctx)
    roles = ("plant", *ROLES) + (("recorder",) if record else ())
    nodes = {r: rclpy.create_node(f"floor_{r}", context=ctx) for r in roles}
    rs = {r: Role(n, r, pattern, frames, record, raw) for r, n in nodes.items()}
    for n in nodes.values():
        ex.add_node(n)
    try:
        return frames / rs["plant"].fly(ex)
    finally:
        ex.shutdown(timeout_sec=1.0)
        for n in nodes.values():
            n.destroy_node()
        rclpy.shutdown(context=ctx)


def flight(pattern: str, frames: int, record: bool, tag: str, raw: bool = False) -> float:
    """One skeleton flight in five (six) processes; returns its frames per wall second."""
    from f16_nodes.node_util import network_safe_env
    from f16_plant.threads import THREAD_ENV

    env = network_safe_env(dict(os.environ) | THREAD_ENV | {"ROS_DOMAIN_ID": str(random.randint(1, 101))})
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    roles = ("plant", *ROLES) + (("recorder",) if record else ())
    flags = (["--record"] if record else []) + (["--raw"] if raw else [])
    procs = {r: subprocess.Popen([sys.executable, __file__, "--role", r, "--pattern", pattern, "--frames",
                                  str(frames), *flags, tag], env=env, stdout=subprocess.PIPE, text=True)
             for r in roles}
    out = {r: p.communicate(timeout=600)[0] for r, p in procs.items()}
    for suffix in (".done",):
        if os.path.exists(tag + suffix):
            os.remove(tag + suffix)
    wall = float(out["plant"].split()[-1])
    return frames / wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=3000, help="frames per flight (default 3000 = 30 s)")
    ap.add_argument("--repeat", type=int, default=2, help="flights per configuration (median; default 2)")
    ap.add_argument("--role", choices=("plant", *ROLES, "recorder"), help=argparse.SUPPRESS)
    ap.add_argument("--pattern", choices=tuple(PATTERNS), default="graph", help=argparse.SUPPRESS)
    ap.add_argument("--record", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--raw", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("tag", nargs="?", default="", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.frames < 100 or a.repeat < 1:
        ap.error(f"--frames must be >= 100 and --repeat >= 1, got {a.frames} and {a.repeat}")
    from f16_plant.threads import limit_math_threads

    limit_math_threads()
    if a.role:
        return node_main(a.role, a.pattern, a.frames, a.tag, a.record, a.raw)
    import tempfile

    import numpy as np

    print(f"rclpy floor of the lockstep graph: {a.frames} frames of {FRAME_S * 1e3:.0f} ms, "
          f"{a.repeat} flights each")
    print("| pattern | messages per frame | publish / take | recorder | graph | frames per s | "
          "real-time factor |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as d:
        for pattern in PATTERNS:
            for raw in (False, True):
                for record in (True, False):
                    for where in ("5 processes", "1 process"):
                        tag = os.path.join(d, f"{pattern}{record}{raw}")
                        fps = [flight(pattern, a.frames, record, f"{tag}{k}", raw) if where != "1 process"
                               else inprocess(pattern, a.frames, record, raw) for k in range(a.repeat)]
                        f = float(np.median(fps))
                        how = "serialized" if raw else "messages"
                        print(f"| {pattern} | {len(topics(pattern))} | {how} | {'on' if record else 'off'} | "
                              f"{where} | {f:.0f} | {f * FRAME_S:.1f} |", flush=True)


if __name__ == "__main__":
    main()
