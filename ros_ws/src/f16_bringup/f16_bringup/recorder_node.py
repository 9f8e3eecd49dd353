"""The recorder node: what ``ros2 bag record -a`` does, with ``rosbags`` (no rosbag2_py here).

Every ``poll_s`` of wall time it looks for new topics and subscribes to each with the QoS of its
publishers (reliable / transient local only if all of them are), taking the serialized CDR
bytes (no deserialisation) and writing them to a rosbag2 directory (MCAP storage +
metadata.yaml). The log time of a message is the sim time at which it was published: the
/clock value last published before it, matched on the DDS source timestamps (all nodes share
the host's clock), so a recorder that lags does not shift the log times. Each topic's metadata
carries its publishers' QoS (``offered_qos_profiles``, so a replay restores latched topics) and
its type hash (RIHS01, from the rosbags typestore). The bag is closed on
SIGINT / SIGTERM; the per-topic counts go to ``counts_file``. Under a namespace it records that
graph's topics (and /rosout) only, under their fully qualified names.
"""

from __future__ import annotations

import bisect
import functools
import json
import os
from collections import Counter
from pathlib import Path

from f16_nodes.node_util import ManagedNode, NodeStartError, declare, flight_topic, main
from f16_nodes.topics import interface_definitions
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosgraph_msgs.msg import Clock


def bag_qos(q: QoSProfile) -> Qos:
    """An rclpy QoS profile as rosbag2's ``offered_qos_profiles`` entry (the enums share their
    numbering; an unset duration is rosbag2's 'infinite', 0 s)."""
    def t(d) -> QosTime:
        ns = int(getattr(d, "nanoseconds", 0))
        return QosTime(ns // 1_000_000_000, ns % 1_000_000_000)

    return Qos(QosHistory(int(q.history)), int(q.depth), QosReliability(int(q.reliability)),
               QosDurability(int(q.durability)), t(q.deadline), t(q.lifespan),
               QosLiveliness(int(q.liveliness)), t(q.liveliness_lease_duration),
               bool(q.avoid_ros_namespace_conventions))


class RecorderNode(ManagedNode):
    """Configure opens the bag and starts the topic discovery; messages are written while the
    node is active (a deactivated recorder pauses); the bag is closed when the node closes."""

    EXECUTOR = "single"  # message-info callbacks (source timestamps): not in the EventsExecutor
    DRAIN_PERIOD_S = 0.005   # wall s between two drains: the recorder polls, it is not in the loop

    def __init__(self, **kw):
        self.writer, self.counts_file = None, ""
        super().__init__("recorder", **kw)

    def configure_node(self) -> None:
        bag = declare(self, "bag_dir", "", "rosbag2 directory to create (must not exist)")
        self.counts_file = declare(self, "counts_file", "", "JSON file for the per-topic message counts")
        poll = declare(self, "poll_s", 0.2, "topic discovery period (wall s)", lo=0.01, hi=10.0)
        nice = declare(self, "cpu_nice", 0, "CPU priority decrease (nice increment) of this process: the "
                       "recorder is not in the control loop (f16-sil sets 10 in real-time mode)", lo=0, hi=19)
        if nice:
            os.nice(nice)
        if not bag:
            raise NodeStartError("parameter bag_dir is required")
        if Path(bag).exists():
            raise NodeStartError(f"bag_dir {bag} exists; rosbag2 needs a new directory")
        Path(bag).parent.mkdir(parents=True, exist_ok=True)
        self.ts = get_typestore(Stores.ROS2_JAZZY)
        types = {}
        for name, text in interface_definitions().items():    # the graph's own messages
            types.update(get_types_from_msg(text, name))
        self.ts.register(types)
        self.writer = Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.open()
        self.conns, self.subs, self.counts, self.pending = {}, {}, Counter(), []
        self.ns_prefix = self.get_namespace().rstrip("/") + "/"  # record this graph's topics only
        self.clock_src: list[int] = []  # DDS source timestamps (ns) of the /clock messages
        self.clock_sim: list[int] = []  # and their sim times (ns)
        self.clock_topic = self.ns_prefix + "clock"  # the graph's /clock (namespace-relative)
        self._subscribe(
            self.clock_topic,
            "rosgraph_msgs/msg/Clock",
            QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE),
        )
        self.create_timer(poll, self._discover)
        self._discover()

    def _discover(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self.subs or not types:
                continue
            if flight_topic(topic, self.ns_prefix) is None:   # another graph's (namespace) topic
                continue
            if types[0] not in self.ts.types:
                self.get_logger().warning(f"{topic}: type {types[0]} unknown to the typestore, not recorded")
                self.subs[topic] = None
                continue
            pubs = self.get_publishers_info_by_topic(topic)
            if not pubs:
                continue
            rel = all(p.qos_profile.reliability == ReliabilityPolicy.RELIABLE for p in pubs)
            tl = all(p.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in pubs)
            self._subscribe(
                topic,
                types[0],
                offered=[bag_qos(p.qos_profile) for p in pubs],
                qos=QoSProfile(
                    history=HistoryPolicy.KEEP_LAST,
                    depth=1000,
                    reliability=ReliabilityPolicy.RELIABLE if rel else ReliabilityPolicy.BEST_EFFORT,
                    durability=DurabilityPolicy.TRANSIENT_LOCAL if tl else DurabilityPolicy.VOLATILE,
                ),
            )

    def _subscribe(self, topic: str, type_name: str, qos: QoSProfile, offered: list | None = None) -> None:
        self.conns[topic] = self.writer.add_connection(topic, type_name, typestore=self.ts,
                                                       offered_qos_profiles=offered or [bag_qos(qos)])
        self.subs[topic] = self.create_subscription(
            self._msg_class(type_name), topic, functools.partial(self._take, topic), qos, raw=True
        )

    @staticmethod
    def _msg_class(type_name: str):
        import importlib

        pkg, _, name = type_name.split("/")
        return getattr(importlib.import_module(f"{pkg}.msg"), name)

    def drain(self) -> int:
        """Take every message queued on every subscription now (serialized, with its DDS info),
        as the executor's callbacks would one by one: the executor rebuilds its wait set for
        each callback, about 120 us per message here against 10 us for ``_take`` itself, and it
        wakes for every message. So ``main`` polls: a non-blocking spin (timers, services), this,
        then ``DRAIN_PERIOD_S`` of sleep; the DDS queues (depth 1000) hold what arrives meanwhile.
        Returns the number taken."""
        if not self.active:
            return 0
        n = 0
        for topic, sub in list(self.subs.items()):
            while sub is not None:
                with sub.handle:
                    got = sub.handle.take_message(sub.msg_type, True)
                if got is None:
                    break
                self._take(topic, got[0], got[1])
                n += 1
        return n

    def _take(self, topic: str, data: bytes, info: dict) -> None:
        if not self.active:
            return
        src = int(info["source_timestamp"])
        self.counts[topic] += 1
        if topic != self.clock_topic:
            self.pending.append((src, topic, data))
            return
        c = deserialize_message(data, Clock).clock
        self.clock_src.append(src)
        self.clock_sim.append(c.sec * 1_000_000_000 + c.nanosec)
        self._flush(src)
        self.writer.write(self.conns[topic], self.clock_sim[-1], data)

    def _flush(self, before_src: int | None = None) -> None:
        """Write the pending messages published before ``before_src`` (None: all)."""
        keep = []
        for src, topic, data in sorted(self.pending, key=lambda p: p[0]):
            if before_src is not None and src >= before_src:
                keep.append((src, topic, data))
                continue
            k = bisect.bisect_right(self.clock_src, src) - 1
            self.writer.write(self.conns[topic], self.clock_sim[k] if k >= 0 else 0, data)
        self.pending = keep
        if len(self.clock_src) > 4096:  # the mapping only needs the recent past
            del self.clock_src[:2048], self.clock_sim[:2048]

    def on_cleanup(self, state):
        self.close()                     # the bag is complete; a new configure needs a new bag_dir
        self.writer = None
        return super().on_cleanup(state)

    def close(self) -> None:
        if self.writer is None:
            return
        self._flush()
        self.writer.close()
        if self.counts_file:
            Path(self.counts_file).parent.mkdir(parents=True, exist_ok=True)
            Path(self.counts_file).write_text(json.dumps(dict(self.counts), indent=1, sort_keys=True))


def run(args=None) -> int:
    return main(RecorderNode, args)


if __name__ == "__main__":
    raise SystemExit(run())
