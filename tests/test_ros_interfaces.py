"""Issue 12 item 3, the typed interfaces: every data topic's message built, published, recorded
by the recorder node and read back from the bag with ``rosbags`` alone (the bag's own message
definitions, no project typestore) by field name; the contract's names are the messages' fields;
a subscription of the wrong type receives nothing, and a value given under a name the message
does not have is refused by name."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402
from f16_bringup.recorder_node import RecorderNode  # noqa: E402
from f16_nodes.node_util import STREAM_QOS  # noqa: E402
from f16_nodes.topics import (  # noqa: E402
    AOA,
    AOA_NAMES,
    COMMAND,
    COMMAND_NAMES,
    FCS_STATUS,
    FRAME,
    PILOT,
    PILOT_NAMES,
    SENSOR_TOPICS,
    STATUS_NAMES,
    TRIM,
    TRIM_NAMES,
    TRUTH,
    TRUTH_NAMES,
    TRUTH_ODOM,
    decode,
    encode,
    fields_of,
    frame_tick,
    msg_class,
    odometry,
    typed,
    values_of,
)
from f16_plant.state import STATE_NAMES  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rosbags.highlevel import AnyReader  # noqa: E402

NAMES = {TRIM: TRIM_NAMES, TRUTH: TRUTH_NAMES, PILOT: PILOT_NAMES, AOA: AOA_NAMES, COMMAND: COMMAND_NAMES,
         FCS_STATUS: STATUS_NAMES}
STAMP_NS = 1_234_567_890


def _values(topic: str) -> dict[str, float]:
    """A distinct value for every field: k + 0.25 for floats, k % 2 for flags, k for counts."""
    f = fields_of(msg_class(topic))
    return {n: (k + 0.25 if t is float else float(k % 2) if t is bool else float(k))
            for k, (n, t) in enumerate(f.items())}


def test_the_messages_fields_are_the_contract_names():
    """One source of truth: each typed topic's fields are exactly its contract names, in order."""
    for topic, names in NAMES.items():
        assert tuple(fields_of(msg_class(topic))) == names, topic
    for t in SENSOR_TOPICS:
        if t.type.startswith("f16_interfaces/"):
            assert tuple(fields_of(msg_class(t.name))) == t.channels, t.name


def test_a_name_the_message_does_not_have_is_refused():
    with pytest.raises(KeyError, match="ActuatorCommand has no field 'elevator_deg'"):
        typed(msg_class(COMMAND), 0, ("throttle", "elevator_deg"), (0.5, 1.0))
    m = typed(msg_class(PILOT), 0, ("nz_cmd_g",), (0.5,))
    assert math.isnan(m.stick_force_n) and values_of(m)["nz_cmd_g"] == 0.5  # not given: NaN


def _spin(ex, cond, timeout_s=30.0):
    t0 = time.monotonic()
    while not cond():
        ex.spin_once(timeout_sec=0.02)
        if time.monotonic() - t0 > timeout_s:
            raise TimeoutError("condition not reached")


def test_every_data_topic_round_trips_through_the_bag_by_field_name(domain_id, tmp_path):
    bag = tmp_path / "bag"
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    try:
        node = rclpy.create_node("round_trip", context=ctx)
        rec = RecorderNode(context=ctx, parameter_overrides=[Parameter("bag_dir", value=str(bag)),
                                                             Parameter("poll_s", value=0.05)])
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        ex.add_node(rec)
        sent = {}
        for t in SENSOR_TOPICS:
            v = np.arange(1, len(t.channels) + 1) + 0.5
            sent[t.name] = (encode(t, STAMP_NS, v), dict(zip(t.channels, v)))
        for topic in NAMES:
            v = _values(topic)
            sent[topic] = (typed(msg_class(topic), STAMP_NS, v, v.values()), v)
        tick = frame_tick(STAMP_NS, {"/sensors/imu": (STAMP_NS - 5_000_000, 7), "/sensors/vanes": (-1, 0)})
        sent[FRAME] = (tick, None)
        x = np.arange(1.0, len(STATE_NAMES) + 1)
        sent[TRUTH_ODOM] = (odometry(STAMP_NS, x), dict(zip(STATE_NAMES, x)))
        pubs = {name: node.create_publisher(type(m), name, STREAM_QOS) for name, (m, _) in sent.items()}
        _spin(ex, lambda: all(rec.subs.get(name) is not None for name in sent))
        for name, (m, _) in sent.items():
            pubs[name].publish(m)
        _spin(ex, lambda: all(rec.counts[name] >= 1 for name in sent))
        rec.close()
        node.destroy_node()
        rec.destroy_node()
    finally:
        rclpy.shutdown(context=ctx)

    got = {}
    with AnyReader([Path(bag)]) as r:        # the bag's own definitions: no typestore passed
        types = {c.topic: c.msgtype for c in r.connections}
        for conn, _, raw in r.messages():
            got[conn.topic] = r.deserialize(raw, conn.msgtype)
    for name, (m, values) in sent.items():
        assert types[name] == f"{type(m).__module__.split('.')[0]}/msg/{type(m).__name__}", name
        back = got[name]
        assert back.header.stamp.sec * 1_000_000_000 + back.header.stamp.nanosec == STAMP_NS
        if name == FRAME:
            assert list(back.topics) == ["/sensors/imu", "/sensors/vanes"]
            assert list(back.last_stamp_s) == [pytest.approx((STAMP_NS - 5_000_000) * 1e-9), -1.0]
            assert list(back.published) == [7, 0]
        elif name == TRUTH_ODOM:
            p, q, v, w = (back.pose.pose.position, back.pose.pose.orientation, back.twist.twist.linear,
                          back.twist.twist.angular)
            got_x = {"north_m": p.x, "east_m": p.y, "down_m": p.z, "q0": q.w, "q1": q.x, "q2": q.y, "q3": q.z,
                     "u_mps": v.x, "v_mps": v.y, "w_mps": v.z, "p_rps": w.x, "q_rps": w.y, "r_rps": w.z}
            assert got_x == {k: values[k] for k in got_x}
            assert (back.header.frame_id, back.child_frame_id) == ("f16/ned", "f16/base_link_frd")
        elif name in NAMES:
            assert {n: float(getattr(back, n)) for n in values} == values, name
        else:
            t = next(t for t in SENSOR_TOPICS if t.name == name)
            assert dict(zip(t.channels, decode(t, back))) == values, name


def test_a_subscription_of_the_wrong_type_fails(domain_id):
    """/fcs/actuator_cmd is an ActuatorCommand. A JointState subscription (the old named vector)
    on it is refused where the topic exists in the same participant (rmw: "incompatible type"),
    and in another participant it receives nothing while a typed one gets every message."""
    from rclpy._rclpy_pybind11 import RCLError
    from sensor_msgs.msg import JointState

    ctxs = [rclpy.Context(), rclpy.Context()]
    for c in ctxs:
        rclpy.init(context=c, domain_id=domain_id)
    try:
        node, other = (rclpy.create_node(n, context=c) for n, c in zip(("typed", "other"), ctxs))
        right, wrong = [], []
        node.create_subscription(msg_class(COMMAND), COMMAND, right.append, STREAM_QOS)
        pub = node.create_publisher(msg_class(COMMAND), COMMAND, STREAM_QOS)
        with pytest.raises(RCLError):
            node.create_subscription(JointState, COMMAND, wrong.append, STREAM_QOS)
        other.create_subscription(JointState, COMMAND, wrong.append, STREAM_QOS)
        ex = SingleThreadedExecutor(context=ctxs[0])
        ex.add_node(node)
        ex2 = SingleThreadedExecutor(context=ctxs[1])
        ex2.add_node(other)
        seen = lambda: dict(node.get_topic_names_and_types()).get(COMMAND, [])  # noqa: E731
        _spin(ex, lambda: "sensor_msgs/msg/JointState" in seen())
        for k in range(5):
            pub.publish(typed(msg_class(COMMAND), k, COMMAND_NAMES, (0.5, 0.01 * k, 0.0, 0.0)))
        _spin(ex, lambda: len(right) == 5)
        end = time.monotonic() + 1.0
        while time.monotonic() < end:
            ex2.spin_once(timeout_sec=0.02)
        assert [m.elevator_rad for m in right] == [0.01 * k for k in range(5)]
        assert wrong == []
        node.destroy_node()
        other.destroy_node()
    finally:
        for c in ctxs:
            rclpy.shutdown(context=c)
