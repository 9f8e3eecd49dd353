"""The SIL topic contract: names, message types, rates, units, frames and QoS of every topic,
and the conversions between the sensor-sample contract (``f16_plant.sensors``) and messages.

One source of truth for the nodes, the recorder, the bag reader and the README's topic table
(``topic_table_markdown``); no rclpy here (the QoS profiles the table names are in
``node_util``). Units are SI and angles rad (REP-103); the body frame is FRD and the
earth frame NED, named in the ``frame_id`` with the REP-103 suffixes. ``sensor_msgs/JointState``
serves as a stamped named vector where no standard message fits: ``name[i]`` carries the unit
suffix of ``position[i]``. Header stamps are the sample's measurement time, so the latency of a
message is (time it was logged) - stamp.
"""

from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from f16_plant.plant import OUTPUT_NAMES
from f16_plant.sensors import DEFAULT_CHANNELS
from f16_plant.state import STATE_NAMES
from f16_plant.topic_contract import (  # noqa: F401  (re-exported: the topic contract)
    BODY_FRAME,
    CHANNEL_INDEX,
    EARTH_FRAME,
    LATCHED_QOS_TEXT,
    SENSOR,
    SENSOR_TOPICS,
    STREAM_QOS_TEXT,
    WIND_FRAME,
    Topic,
    check_topic_grouping,
)
from f16_plant.transport import SampleHold
from sensor_msgs.msg import FluidPressure, Imu, JointState

CLOCK = "/clock"
FRAME = "/plant/frame"
TRIM = "/plant/trim"
TRUTH = "/truth/state"
PILOT = "/pilot/input"
AOA = "/estimator/aoa"
COMMAND = "/fcs/actuator_cmd"
FCS_STATUS = "/fcs/status"
DIAGNOSTICS = "/diagnostics"
INJECT = "/plant/inject"

TRIM_NAMES = (
    "altitude_m",
    "airspeed_mps",
    "gamma_rad",
    "xcg",
    "weight_factor",
    "alpha_rad",
    "elevator_rad",
    "throttle",
    "qbar_pa",
    "mach",
    "plant_dt_s",
    "frame_s",
    "warmup_s",
    "duration_s",
    "lockstep",
)
TRUTH_NAMES = tuple(OUTPUT_NAMES) + tuple("state_" + n for n in STATE_NAMES)
AOA_NAMES = ("alpha_hat_rad", "alpha_used_rad", "alpha_model_rad", "residual_rad", "vane_failed", "model_ok")
COMMAND_NAMES = ("throttle", "elevator_rad", "aileron_rad", "rudder_rad")
STATUS_NAMES = (
    "nz_cmd_g",
    "nz_target_g",
    "input_faults",
    "elevator_saturated",
    "autothrottle_on",
    "nz_cmd_limited_g",
    "protection_active",
    "schedule_out_of_range",
    "failsafe",
)
PILOT_NAMES = ("nz_cmd_g", "stick_force_n", "roll_rate_cmd_rps", "throttle", "autothrottle", "speed_ref_mps")

OTHER_TOPICS: tuple[Topic, ...] = (
    Topic(
        CLOCK,
        "rosgraph_msgs/msg/Clock",
        "200 Hz sim (every plant step)",
        "s",
        "-",
        "reliable, volatile, depth 100",
        "simulated time, owned by the plant",
    ),
    Topic(
        FRAME,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "s; count",
        "-",
        STREAM_QOS_TEXT,
        "frame tick at the stamp: per sensor topic (name) the stamp of the last message published "
        "(position, s) and the messages published so far (velocity)",
    ),
    Topic(
        TRIM,
        "sensor_msgs/msg/JointState",
        "once",
        "SI (names)",
        "-",
        LATCHED_QOS_TEXT,
        "the trim the flight starts from and the timing: " + ", ".join(TRIM_NAMES),
    ),
    Topic(
        INJECT,
        "std_msgs/msg/String",
        "on demand",
        "s, SI",
        "-",
        STREAM_QOS_TEXT,
        "fault injection, YAML: {faults: [scenario-format sensor faults], loss: {topics, probability, "
        "start_s, end_s}, delay: {topics, extra_s, start_s, end_s}}",
    ),
    Topic(
        TRUTH,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "SI (names)",
        EARTH_FRAME,
        "reliable, volatile, depth 100",
        "true plant outputs and state (for logging only)",
    ),
    Topic(
        PILOT,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "g, N, rad/s, 1, bool, m/s",
        "-",
        STREAM_QOS_TEXT,
        "pilot inputs of the scenario (stick_force_n / speed_ref_mps only when given): "
        + ", ".join(PILOT_NAMES),
    ),
    Topic(
        AOA,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "rad; bool",
        WIND_FRAME,
        STREAM_QOS_TEXT,
        "AoA estimate and the AoA selected for the law: " + ", ".join(AOA_NAMES),
    ),
    Topic(
        COMMAND,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "1, rad",
        BODY_FRAME,
        STREAM_QOS_TEXT,
        "actuator commands, stamped with the frame they answer: " + ", ".join(COMMAND_NAMES),
    ),
    Topic(
        FCS_STATUS,
        "sensor_msgs/msg/JointState",
        "100 Hz",
        "g; bits; bool",
        "-",
        STREAM_QOS_TEXT,
        "control-law status: " + ", ".join(STATUS_NAMES),
    ),
    Topic(
        DIAGNOSTICS,
        "diagnostic_msgs/msg/DiagnosticArray",
        "10 Hz and on change",
        "-",
        "-",
        "reliable, volatile, depth 100",
        "vane health (estimator), failsafe and rejected inputs (controller)",
    ),
)
ALL_TOPICS = SENSOR_TOPICS + OTHER_TOPICS


def topic_table_markdown() -> str:
    """The README's topic table."""
    rows = ["| topic | type | rate | units | frame_id | QoS | content |", "|---|---|---|---|---|---|---|"]
    for t in ALL_TOPICS:
        rows.append(
            f"| `{t.name}` | `{t.type}` | {t.rate} | {t.units} | `{t.frame}` | {t.qos} | {t.description} |"
        )
    return "\n".join(rows)


def stamp(ns: int) -> Time:
    """builtin_interfaces/Time from integer nanoseconds (>= 0)."""
    if ns < 0:
        raise ValueError(f"ROS time must be >= 0 ns, got {ns}")
    return Time(sec=int(ns // 1_000_000_000), nanosec=int(ns % 1_000_000_000))


def ns_of(t: Time) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


def named(ns: int, names, values, frame_id: str = "") -> JointState:
    """A JointState used as a stamped named vector."""
    m = JointState()
    m.header.stamp = stamp(ns)
    m.header.frame_id = frame_id
    m.name = list(names)
    m.position = [float(v) for v in values]
    return m


def values_of(m: JointState) -> dict[str, float]:
    """name -> position of a named vector; ValueError if the lengths differ."""
    if len(m.name) != len(m.position):
        raise ValueError(f"JointState has {len(m.name)} names but {len(m.position)} positions")
    return dict(zip(m.name, m.position))


_SIGMA2 = {c.name: (c.noise_density**2) * c.rate_hz / 2.0 for c in DEFAULT_CHANNELS}  # variance, unit^2


def encode(topic: Topic, ns: int, values: np.ndarray):
    """The message of ``topic`` carrying its channel ``values`` (topic.channels order), stamped ``ns``."""
    if topic.type == "sensor_msgs/msg/Imu":
        m = Imu()
        m.orientation_covariance[0] = -1.0
        m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = (float(v) for v in values[:3])
        m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = (
            float(v) for v in values[3:]
        )
        for k in range(3):
            m.angular_velocity_covariance[4 * k] = _SIGMA2[topic.channels[k]]
            m.linear_acceleration_covariance[4 * k] = _SIGMA2[topic.channels[3 + k]]
    elif topic.type == "sensor_msgs/msg/FluidPressure":
        m = FluidPressure()
        m.fluid_pressure = float(values[0])
        m.variance = _SIGMA2[topic.channels[0]]
    else:
        return named(ns, topic.channels, values, topic.frame)
    m.header.stamp = stamp(ns)
    m.header.frame_id = topic.frame
    return m


def decode(topic: Topic, m) -> np.ndarray:
    """The channel values (topic.channels order) of a message of ``topic``."""
    if topic.type == "sensor_msgs/msg/Imu":
        a, f = m.angular_velocity, m.linear_acceleration
        return np.array([a.x, a.y, a.z, f.x, f.y, f.z])
    if topic.type == "sensor_msgs/msg/FluidPressure":
        return np.array([m.fluid_pressure])
    d = values_of(m)
    return np.array([d.get(c, math.nan) for c in topic.channels])


MSG_TYPES = {
    "sensor_msgs/msg/Imu": Imu,
    "sensor_msgs/msg/FluidPressure": FluidPressure,
    "sensor_msgs/msg/JointState": JointState,
}


class SampleAssembler(SampleHold):
    """Rebuilds the sensor sample from the sensor topics (``SampleHold``: the latest message of
    each topic, their stamps and ages), and completeness against a frame tick."""

    def __init__(self):
        super().__init__()
        self.received = {t.name: 0 for t in SENSOR_TOPICS}

    def update(self, topic_name: str, msg) -> list[str]:
        """Take one message; returns the channels whose value is not finite (to be logged)."""
        t = SENSOR[topic_name]
        v = decode(t, msg)
        self.put(topic_name, ns_of(msg.header.stamp), v)
        self.received[topic_name] += 1
        return [c for c, x in zip(t.channels, v) if not math.isfinite(x)]

    def missing(self, frame: JointState) -> list[str]:
        """The topics that have not yet delivered up to the last stamp the frame tick lists."""
        return [name for name, last_s in zip(frame.name, frame.position)
                if name in self.stamp_ns and last_s >= 0 and self.stamp_ns[name] < round(last_s * 1e9)]

    def complete(self, frame: JointState) -> bool:
        """True when every topic has delivered up to the last stamp the frame tick lists."""
        return not self.missing(frame)
