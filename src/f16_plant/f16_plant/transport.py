"""The sensor link of the SIL graph without ROS: the transport faults (message loss and added
latency on chosen sensor topics, in flight-time windows), each topic first in first out, and
the flight computer's zero-order hold of the latest message of each topic. The plant node
publishes what ``TransportLink`` releases and the FCS nodes read through ``SampleHold``
(``f16_nodes.topics.SampleAssembler``); the offline runner flies the same two, so a loss
window flies the same offline and in the graph (issue 12).

Times are integer nanoseconds of ROS time (``now_ns``) next to the flight time ``t_s`` (s) the
fault windows use. Transport settings: the flat ``TRANSPORT_FAULTS`` keys of
``f16_nodes.injection`` (``loss_topics``, ``loss_probability``, ``loss_start_s``, ...).
"""

from __future__ import annotations

import numpy as np

from f16_plant.sensors import CHANNEL_NAMES, assemble_sample
from f16_plant.topic_contract import CHANNEL_INDEX, SENSOR_TOPICS

MAX_INPUT_AGE_S = 0.06   # s: a sensor topic whose newest sample is older at a frame is lost (failsafe);
                         # 3 periods of the slowest stream the law needs (the 50 Hz air data) less
                         # its 20 ms latency
NO_TRANSPORT_FAULTS = {"loss_topics": "", "loss_probability": 0.0, "loss_start_s": 0.0, "loss_end_s": 1e9,
                       "delay_topics": "", "delay_extra_s": 0.0, "delay_start_s": 0.0, "delay_end_s": 1e9}


def transport_fault_active(settings: dict, kind: str, topic: str, t_s: float) -> bool:
    """Whether the 'loss' or 'delay' fault applies to ``topic`` at flight time ``t_s``."""
    return (
        topic in settings[f"{kind}_topics"].split(",")
        and settings[f"{kind}_start_s"] <= t_s < settings[f"{kind}_end_s"]
    )


class TransportLink:
    """Sensor messages from the sensors to the flight computer. ``settings`` (the transport
    faults) may be replaced at any time (a /plant/inject message); the loss draws come from one
    generator seeded ``seed + 7``, one draw per message offered inside a loss window."""

    def __init__(self, settings: dict, seed: int):
        self.settings = dict(settings)
        self.rng = np.random.default_rng(seed + 7)
        self.released = {t.name: 0 for t in SENSOR_TOPICS}   # latest release time (ns) per topic
        self.outbox: list[tuple[int, str, int, np.ndarray]] = []
        self.delivered = {t.name: [-1, 0] for t in SENSOR_TOPICS}   # stamp (ns) of the last released, count

    def offer(self, topic: str, t_s: float, now_ns: int, meas_ns: int, values: np.ndarray) -> None:
        """A message of ``topic`` measured at ``meas_ns``, sent at ``now_ns``: dropped, delayed or
        queued for release; a topic keeps its order (a delayed message holds back later ones)."""
        s = self.settings
        if transport_fault_active(s, "loss", topic, t_s) and self.rng.random() < s["loss_probability"]:
            return
        extra = round(s["delay_extra_s"] * 1e9) if transport_fault_active(s, "delay", topic, t_s) else 0
        release = max(now_ns + extra, self.released[topic])
        self.released[topic] = release
        self.outbox.append((release, topic, meas_ns, values))

    def offer_update(self, t_s: float, now_ns: int, sensors, dt_ns: int) -> None:
        """Offer what ``sensors`` (a ``SensorSuite`` just updated) delivered at ``now_ns``: one
        message per topic whose channels are fresh, stamped with its measurement time (the
        channels of a topic share rate and latency, ``check_topic_grouping``)."""
        fresh, lat = sensors.delivered()
        vals = sensors.channel_values()
        for t in SENSOR_TOPICS:
            idx = CHANNEL_INDEX[t.name]
            if fresh[idx[0]]:
                self.offer(t.name, t_s, now_ns, now_ns - int(lat[idx[0]]) * dt_ns, vals[idx])

    def due(self, now_ns: int) -> list[tuple[str, int, np.ndarray]]:
        """The messages released by ``now_ns``, in the order they were offered: (topic, meas_ns,
        values)."""
        out = [(name, meas, v) for release, name, meas, v in self.outbox if release <= now_ns]
        self.outbox = [item for item in self.outbox if item[0] > now_ns]
        for name, meas, _ in out:
            self.delivered[name] = [meas, self.delivered[name][1] + 1]
        return out


class SampleHold:
    """The latest message of each sensor topic (zero-order hold, as the flight computer reads
    its inputs), its measurement stamp, and the sensor sample assembled from them."""

    def __init__(self):
        self.values = np.full(len(CHANNEL_NAMES), np.nan)
        self.stamp_ns = {t.name: -1 for t in SENSOR_TOPICS}

    def put(self, topic: str, meas_ns: int, values: np.ndarray) -> None:
        self.values[CHANNEL_INDEX[topic]] = values
        self.stamp_ns[topic] = max(self.stamp_ns[topic], meas_ns)

    def stale(self, now_ns: int, max_age_s: float) -> list[str]:
        """Topics whose latest message was measured more than ``max_age_s`` before ``now_ns``."""
        lim = now_ns - round(max_age_s * 1e9)
        return [n for n, s in self.stamp_ns.items() if s < lim]

    def sample(self, blank: list[str] = ()) -> np.ndarray:
        """The sensor sample; the channels of the topics in ``blank`` are NaN (no valid value)."""
        v = self.values.copy()
        for n in blank:
            v[CHANNEL_INDEX[n]] = np.nan
        return assemble_sample(v)
