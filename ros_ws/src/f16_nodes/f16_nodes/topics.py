"""The SIL topic contract: names, message types, rates, units, frames and QoS of every topic,
and the conversions between the sensor-sample contract (``f16_plant.sensors``) and messages.

One source of truth for the nodes, the recorder, the bag reader and the README's topic table
(``topic_table_markdown``); no rclpy here (the QoS profiles the table names are in
``node_util``). Units are SI and angles rad (REP-103); the body frame is FRD and the
earth frame NED, named in the ``frame_id`` with the REP-103 suffixes. Where no standard message
fits, the types are ``f16_interfaces`` messages whose field names are the contract's names (with
the unit suffix; ``ros_ws/src/f16_interfaces/msg`` has the unit of every field in its comment), so
``typed`` and ``values_of`` convert any of them by name. Header stamps are the sample's measurement
time, so the latency of a message is (time it was logged) - stamp.
"""

from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from f16_interfaces import msg as f16_msg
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
from nav_msgs.msg import Odometry
from sensor_msgs.msg import FluidPressure, Imu

CLOCK = "/clock"
FRAME = "/plant/frame"
TRIM = "/plant/trim"
TRUTH = "/truth/state"
TRUTH_ODOM = "/truth/odometry"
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
AOA_NAMES = ("alpha_hat_rad", "alpha_used_rad", "alpha_model_rad", "residual_rad", "vane_failed", "model_ok",
             "vane_suspect")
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
        "f16_interfaces/msg/FrameTick",
        "100 Hz",
        "s; count",
        "-",
        STREAM_QOS_TEXT,
        "frame tick at the stamp: per sensor topic (topics) the stamp of the last message published "
        "(last_stamp_s) and the messages published so far (published)",
    ),
    Topic(
        TRIM,
        "f16_interfaces/msg/Trim",
        "once",
        "SI (field names)",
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
        "f16_interfaces/msg/TruthState",
        "100 Hz",
        "SI (field names)",
        EARTH_FRAME,
        "reliable, volatile, depth 100",
        "true plant outputs and state (for logging only)",
    ),
    Topic(
        TRUTH_ODOM,
        "nav_msgs/msg/Odometry",
        "100 Hz",
        "m, 1, m/s, rad/s",
        f"{EARTH_FRAME} -> {BODY_FRAME}",
        "reliable, volatile, depth 100",
        "true pose (position NED, orientation of the FRD body frame in NED) and twist (body-axis "
        "velocity u, v, w and rates p, q, r, in the child frame) for standard tools; no covariance "
        "(-1)",
    ),
    Topic(
        PILOT,
        "f16_interfaces/msg/PilotInput",
        "100 Hz",
        "g, N, rad/s, 1, bool, m/s",
        "-",
        STREAM_QOS_TEXT,
        "pilot inputs of the scenario (stick_force_n / speed_ref_mps only when given): "
        + ", ".join(PILOT_NAMES),
    ),
    Topic(
        AOA,
        "f16_interfaces/msg/AoaEstimate",
        "100 Hz",
        "rad; bool",
        WIND_FRAME,
        STREAM_QOS_TEXT,
        "AoA estimate and the AoA selected for the law: " + ", ".join(AOA_NAMES),
    ),
    Topic(
        COMMAND,
        "f16_interfaces/msg/ActuatorCommand",
        "100 Hz",
        "1, rad",
        BODY_FRAME,
        STREAM_QOS_TEXT,
        "actuator commands, stamped with the frame they answer: " + ", ".join(COMMAND_NAMES),
    ),
    Topic(
        FCS_STATUS,
        "f16_interfaces/msg/FcsStatus",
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
TOPIC = {t.name: t for t in ALL_TOPICS}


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


_FIELDS: dict[type, dict[str, type]] = {}
_CAST = {"double": float, "float": float, "boolean": bool}


def fields_of(cls) -> dict[str, type]:
    """field name -> Python type of an ``f16_interfaces`` message class (the header left out)."""
    if cls not in _FIELDS:
        _FIELDS[cls] = {n: _CAST.get(t, int) for n, t in cls.get_fields_and_field_types().items()
                        if n != "header"}
    return _FIELDS[cls]


def typed(cls, ns: int, names, values, frame_id: str = ""):
    """A message of the ``f16_interfaces`` class ``cls`` with ``names[i] = values[i]``, stamped
    ``ns``; the fields not named are NaN (float) or their default. KeyError naming a name that
    is not a field of ``cls``."""
    f = fields_of(cls)
    given = dict(zip(names, values))
    unknown = [n for n in given if n not in f]
    if unknown:
        raise KeyError(f"{cls.__name__} has no field {unknown[0]!r}; fields: {list(f)}")
    m = cls()
    m.header.stamp = stamp(ns)
    m.header.frame_id = frame_id
    for n, t in f.items():                 # each field set once: given, or NaN for a float not given
        if n in given:
            setattr(m, n, t(given[n]))
        elif t is float:
            setattr(m, n, math.nan)
    return m


def values_of(m) -> dict[str, float]:
    """field name -> value (float) of a typed message (the header left out); NaN fields
    are the ones not given."""
    return {n: float(getattr(m, n)) for n in fields_of(type(m))}


PILOT_OPTIONAL = ("stick_force_n", "speed_ref_mps")   # NaN on /pilot/input: not given


def pilot_values(m) -> dict[str, float]:
    """The values of a /pilot/input message without the optional ones it does not give (NaN)."""
    return {k: v for k, v in values_of(m).items() if not (k in PILOT_OPTIONAL and math.isnan(v))}


_X = {n: i for i, n in enumerate(STATE_NAMES)}


def odometry(ns: int, x) -> Odometry:
    """/truth/odometry of the plant state ``x`` (``f16_plant.state.STATE_NAMES``): the pose of the
    body (FRD) frame in the earth (NED) frame, the quaternion (q0 scalar) as ROS orders it
    (x, y, z, w), and the twist in the body frame; covariances unknown (-1)."""
    m = Odometry()
    m.header.stamp = stamp(ns)
    m.header.frame_id, m.child_frame_id = EARTH_FRAME, BODY_FRAME
    p, o = m.pose.pose.position, m.pose.pose.orientation
    p.x, p.y, p.z = (float(x[_X[n]]) for n in ("north_m", "east_m", "down_m"))
    o.w, o.x, o.y, o.z = (float(x[_X[n]]) for n in ("q0", "q1", "q2", "q3"))
    v, w = m.twist.twist.linear, m.twist.twist.angular
    v.x, v.y, v.z = (float(x[_X[n]]) for n in ("u_mps", "v_mps", "w_mps"))
    w.x, w.y, w.z = (float(x[_X[n]]) for n in ("p_rps", "q_rps", "r_rps"))
    m.pose.covariance[0] = m.twist.covariance[0] = -1.0
    return m


def frame_tick(ns: int, last: dict[str, tuple[int, int]]):
    """The frame tick: per sensor topic its last published stamp (ns, -1: none) and count."""
    m = f16_msg.FrameTick()
    m.header.stamp = stamp(ns)
    m.topics = list(last)
    m.last_stamp_s = [v[0] * 1e-9 if v[0] >= 0 else -1.0 for v in last.values()]
    m.published = [int(v[1]) for v in last.values()]
    return m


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
        return typed(MSG_TYPES[topic.type], ns, topic.channels, values, topic.frame)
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
    return np.array([float(getattr(m, c)) for c in topic.channels])


MSG_TYPES = {
    "nav_msgs/msg/Odometry": Odometry,
    "sensor_msgs/msg/Imu": Imu,
    "sensor_msgs/msg/FluidPressure": FluidPressure,
    **{f"f16_interfaces/msg/{n}": getattr(f16_msg, n) for n in (
        "AirData", "Attitude", "Vanes", "Surfaces", "FrameTick", "Trim", "TruthState", "PilotInput",
        "AoaEstimate", "ActuatorCommand", "FcsStatus")},
}


def interface_definitions() -> dict[str, str]:
    """"f16_interfaces/msg/X" -> the text of X.msg, from the installed package's share/ (the
    ament index, else this interpreter's prefix, where bootstrap installs it): what the recorder
    registers with ``rosbags`` so that the bag carries the definitions."""
    import sys
    from pathlib import Path

    try:
        from ament_index_python.packages import get_package_share_directory

        share = Path(get_package_share_directory("f16_interfaces"))
    except (ImportError, LookupError, OSError):           # OSError: no AMENT_PREFIX_PATH
        share = Path(sys.prefix) / "share" / "f16_interfaces"
    return {f"f16_interfaces/msg/{p.stem}": p.read_text() for p in sorted((share / "msg").glob("*.msg"))}


def msg_class(topic_name: str):
    """The message class of a topic of the contract (canonical name)."""
    return MSG_TYPES[TOPIC[topic_name].type]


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

    def missing(self, frame) -> list[str]:
        """The topics that have not yet delivered up to the last stamp the frame tick lists."""
        return [name for name, last_s in zip(frame.topics, frame.last_stamp_s)
                if name in self.stamp_ns and last_s >= 0 and self.stamp_ns[name] < round(last_s * 1e9)]

    def complete(self, frame) -> bool:
        """True when every topic has delivered up to the last stamp the frame tick lists."""
        return not self.missing(frame)
