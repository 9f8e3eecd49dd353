"""The sensor topics of the SIL graph as data, without ROS: names, channels, rates, units,
frames and QoS (the ROS message types by name), and the grouping check. The plant node and the
bag reader take them from ``f16_nodes.topics``; the offline runner's transport model
(``f16_plant.transport``) from here, so both fly one contract."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from f16_plant.sensors import IS_CH

BODY_FRAME = "f16/base_link_frd"
EARTH_FRAME = "f16/ned"
WIND_FRAME = "f16/wind"


@dataclass(frozen=True)
class Topic:
    name: str
    type: str  # ROS interface name pkg/msg/Name
    rate: str
    units: str
    frame: str
    qos: str
    description: str
    channels: tuple[str, ...] = ()  # sensor-sample channels carried (sensor topics)


STREAM_QOS_TEXT = "reliable, transient local, depth 10"   # node_util.STREAM_QOS, as the table says
SENSOR_QOS_TEXT = STREAM_QOS_TEXT + "; realtime with sensor_qos best_effort: best effort, volatile, depth 10"
LATCHED_QOS_TEXT = "reliable, transient local, depth 1 (latched)"   # node_util.LATCHED_QOS
SENSOR_TOPICS: tuple[Topic, ...] = (
    Topic(
        "/sensors/imu",
        "sensor_msgs/msg/Imu",
        "200 Hz",
        "rad/s; m/s^2 (specific force at the IMU)",
        BODY_FRAME,
        SENSOR_QOS_TEXT,
        "gyros p, q, r and accelerometers fx, fy, fz; no orientation (covariance[0] = -1)",
        ("p_rps", "q_rps", "r_rps", "fx_mps2", "fy_mps2", "fz_mps2"),
    ),
    Topic(
        "/sensors/attitude",
        "f16_interfaces/msg/Attitude",
        "100 Hz",
        "rad",
        BODY_FRAME,
        SENSOR_QOS_TEXT,
        "INS Euler angles of the FRD body frame from NED (3-2-1): phi_rad, theta_rad, psi_rad",
        ("phi_rad", "theta_rad", "psi_rad"),
    ),
    Topic(
        "/sensors/static_pressure",
        "sensor_msgs/msg/FluidPressure",
        "100 Hz",
        "Pa",
        BODY_FRAME,
        SENSOR_QOS_TEXT,
        "static pressure ps",
        ("ps_pa",),
    ),
    Topic(
        "/sensors/dynamic_pressure",
        "sensor_msgs/msg/FluidPressure",
        "100 Hz",
        "Pa",
        BODY_FRAME,
        SENSOR_QOS_TEXT,
        "dynamic pressure qbar",
        ("qbar_pa",),
    ),
    Topic(
        "/sensors/air_data",
        "f16_interfaces/msg/AirData",
        "100 Hz",
        "m/s, 1, m",
        WIND_FRAME,
        SENSOR_QOS_TEXT,
        "air-data computer: vt_mps, mach, alt_m (pressure altitude)",
        ("vt_mps", "mach", "alt_m"),
    ),
    Topic(
        "/sensors/vanes",
        "f16_interfaces/msg/Vanes",
        "100 Hz",
        "rad",
        WIND_FRAME,
        SENSOR_QOS_TEXT,
        "AoA and sideslip vanes: alpha_rad, beta_rad",
        ("alpha_rad", "beta_rad"),
    ),
    Topic(
        "/sensors/surfaces",
        "f16_interfaces/msg/Surfaces",
        "100 Hz",
        "rad",
        BODY_FRAME,
        SENSOR_QOS_TEXT,
        "surface position transducers: elevator_rad, lef_rad",
        ("elevator_rad", "lef_rad"),
    ),
)
SENSOR = {t.name: t for t in SENSOR_TOPICS}
CHANNEL_INDEX = {t.name: np.array([IS_CH[c] for c in t.channels]) for t in SENSOR_TOPICS}  # in CHANNEL_NAMES


def check_topic_grouping(channels) -> None:
    """The channels one topic carries must share rate and latency (one message per sample);
    ValueError naming the topic otherwise. ``channels``: the sensor suite's ``ChannelSpec``s."""
    spec = {c.name: c for c in channels}
    for t in SENSOR_TOPICS:
        timing = {(spec[c].rate_hz, spec[c].latency_s) for c in t.channels}
        if len(timing) > 1:
            raise ValueError(
                f"{t.name}: channels {t.channels} have different (rate Hz, latency s) {sorted(timing)}"
            )
