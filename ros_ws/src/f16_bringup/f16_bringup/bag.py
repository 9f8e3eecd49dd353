"""Reading a SIL bag (rosbag2 directory, MCAP or sqlite3) with ``rosbags``: per-topic counts and
messages, the measured sensor latency (log time - header stamp), and the flight's time
histories under the offline runner's signal names (``f16_sim.runner.RunResult``).

Signals are aligned on the plant's frame ticks (/plant/frame): truth from /truth/state, the
sample the law read from the sensor message each tick names (its last stamp per topic), with the
AoA replaced by the estimator's selection when the law flew it, and the law's commands and
status at the tick.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from f16_nodes.node_util import flight_topic
from f16_nodes.topics import AOA, COMMAND, FCS_STATUS, FRAME, SENSOR, SENSOR_TOPICS, TRIM, TRUTH, decode
from f16_plant.sensors import CHANNEL_NAMES, IS_CH, SAMPLE_NAMES, assemble_sample
from rosbags.highlevel import AnyReader


@dataclass
class Msg:
    log_ns: int
    stamp_ns: int
    msg: object


def _stamp(m) -> int:
    h = getattr(m, "header", None)
    if h is not None:
        return h.stamp.sec * 1_000_000_000 + h.stamp.nanosec
    c = getattr(m, "clock", None)
    return c.sec * 1_000_000_000 + c.nanosec if c is not None else -1


def bag_namespace(topics) -> str:
    """The namespace the graph of a bag flew under ("" for the root), from its /plant/trim."""
    for t in topics:
        if t.endswith(TRIM):
            return t[: -len(TRIM)]
    return ""


def _canonical(r) -> dict:
    """connection id -> the canonical flight topic name ("/sensors/imu" whatever the namespace)."""
    ns = bag_namespace({c.topic for c in r.connections})
    return {c.id: flight_topic(c.topic, ns) or c.topic for c in r.connections}


def read_bag(path: str | Path, topics: list[str] | None = None) -> dict[str, list[Msg]]:
    """All messages of ``topics`` (None: all) by canonical topic name, in log order."""
    out: dict[str, list[Msg]] = {}
    with AnyReader([Path(path)]) as r:
        name = _canonical(r)
        conns = [c for c in r.connections if topics is None or name[c.id] in topics]
        for c in r.connections:
            out.setdefault(name[c.id], [])
        for conn, t_ns, raw in r.messages(connections=conns):
            m = r.deserialize(raw, conn.msgtype)
            out[name[conn.id]].append(Msg(t_ns, _stamp(m), m))
    return out


def bag_counts(path: str | Path) -> dict[str, int]:
    """Messages per canonical topic name, from the bag's metadata."""
    with AnyReader([Path(path)]) as r:
        name = _canonical(r)
        n: dict[str, int] = {}
        for c in r.connections:
            n[name[c.id]] = n.get(name[c.id], 0) + c.msgcount
        return n


def sensor_latency(msgs: dict[str, list[Msg]]) -> dict[str, np.ndarray]:
    """Log time - stamp (s) of every message on each sensor topic, after flight time 0."""
    warm = _warm_ns(msgs)
    return {
        t: np.array([(m.log_ns - m.stamp_ns) * 1e-9 for m in msgs.get(t, []) if m.stamp_ns >= warm])
        for t in SENSOR
    }


def _warm_ns(msgs) -> int:
    return round(msgs[TRIM][0].msg.warmup_s * 1e9)


def fields(m) -> dict[str, float]:
    """field name -> value (float) of a decoded f16_interfaces message, the header left out."""
    return {f.name: float(getattr(m, f.name)) for f in dataclasses.fields(m)
            if f.name != "header" and not f.name.startswith("__")}


def _named(msgs: list[Msg]) -> dict[int, dict[str, float]]:
    """stamp ns -> {field: value} of a typed topic."""
    return {m.stamp_ns: fields(m.msg) for m in msgs}


def flight_signals(msgs: dict[str, list[Msg]]) -> dict[str, np.ndarray]:
    """Time histories at the frame ticks from flight time 0, named as ``RunResult.signals``."""
    warm = _warm_ns(msgs)
    ticks = list({m.stamp_ns: m for m in reversed(msgs[FRAME]) if m.stamp_ns >= warm}.values())[::-1]
    truth, aoa = _named(msgs[TRUTH]), _named(msgs.get(AOA, []))
    cmd, st = _named(msgs.get(COMMAND, [])), _named(msgs.get(FCS_STATUS, []))
    by_stamp = {t.name: {m.stamp_ns: m.msg for m in msgs.get(t.name, [])} for t in SENSOR_TOPICS}
    tick_ns = [m.stamp_ns for m in ticks if m.stamp_ns in truth]
    sig: dict[str, list] = {"t_s": [(n - warm) * 1e-9 for n in tick_ns]}

    vals = np.full(len(CHANNEL_NAMES), np.nan)
    samples = []
    for m in ticks:
        if m.stamp_ns not in truth:
            continue
        for name, last_s in zip(m.msg.topics, m.msg.last_stamp_s):
            msg = by_stamp[name].get(round(last_s * 1e9)) if last_s >= 0 else None
            if msg is not None:
                vals[[IS_CH[c] for c in SENSOR[name].channels]] = decode(SENSOR[name], msg)
        samples.append(assemble_sample(vals))
    s = np.array(samples)
    for k in truth[tick_ns[0]]:
        sig[k] = [truth[n][k] for n in tick_ns]
    nan = math.nan
    for k, n in enumerate(SAMPLE_NAMES):        # what the sensors gave (the vane also after a fault),
        sig["meas_" + n] = s[:, k]              # as the offline runner records it
    pairs = {
        "nz_cmd_g": (st, "nz_cmd_g"),
        "nz_target_g": (st, "nz_target_g"),
        "throttle_cmd": (cmd, "throttle"),
        "elevator_cmd_rad": (cmd, "elevator_rad"),
        "aileron_cmd_rad": (cmd, "aileron_rad"),
        "rudder_cmd_rad": (cmd, "rudder_rad"),
        "input_faults": (st, "input_faults"),
        "elevator_saturated": (st, "elevator_saturated"),
        "autothrottle_on": (st, "autothrottle_on"),
        "nz_cmd_limited_g": (st, "nz_cmd_limited_g"),
        "protection_active": (st, "protection_active"),
        "schedule_out_of_range": (st, "schedule_out_of_range"),
        "failsafe": (st, "failsafe"),
        "alpha_hat_rad": (aoa, "alpha_hat_rad"),
        "alpha_used_rad": (aoa, "alpha_used_rad"),
        "alpha_model_rad": (aoa, "alpha_model_rad"),
        "aoa_residual_rad": (aoa, "residual_rad"),
        "vane_failed": (aoa, "vane_failed"),
        "vane_suspect": (aoa, "vane_suspect"),
    }
    for k, (src, key) in pairs.items():
        sig[k] = [src.get(n, {}).get(key, nan) for n in tick_ns]
    return {k: np.asarray(v, dtype=float) for k, v in sig.items()}
