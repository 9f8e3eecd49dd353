"""Fault injection of the SIL plant, without ROS: the sensor faults of the scenario format and
the transport faults (message loss, added latency on chosen topics) with their settings and the
parser of a /plant/inject message (YAML ``{faults: [...], loss: {...}, delay: {...}}``)."""

from __future__ import annotations

import yaml

from f16_plant.sensors import Fault, fault_from_dict

TRANSPORT_FAULTS = {
    "loss_topics": ("", "comma-separated topics whose messages are dropped"),
    "loss_probability": (0.0, "probability that a message of those topics is dropped"),
    "loss_start_s": (0.0, "message loss from this flight time (s)"),
    "loss_end_s": (1e9, "message loss until this flight time (s)"),
    "delay_topics": ("", "comma-separated topics published late"),
    "delay_extra_s": (0.0, "added latency of those topics (s)"),
    "delay_start_s": (0.0, "added latency from this flight time (s)"),
    "delay_end_s": (1e9, "added latency until this flight time (s)"),
}


def parse_faults(text: str) -> tuple[Fault, ...]:
    """Sensor faults from a YAML list in the scenario format; ValueError naming the bad one."""
    d = yaml.safe_load(text) if text.strip() else []
    if not isinstance(d, list):
        raise ValueError(f"faults must be a YAML list, got {text!r}")
    return tuple(fault_from_dict(f) for f in d)


def parse_injection(text: str, faults: tuple[Fault, ...], transport: dict) -> tuple[tuple[Fault, ...], dict]:
    """Apply the injection ``text`` to the current sensor faults and transport-fault settings;
    returns the new ones (keys absent from ``text`` keep their value). ValueError if malformed."""
    try:
        d = yaml.safe_load(text) or {}
    except yaml.YAMLError as e:
        raise ValueError(f"not YAML: {e}") from None
    if not isinstance(d, dict) or set(d) - {"faults", "loss", "delay"}:
        raise ValueError("needs a mapping with the keys faults / loss / delay")
    if "faults" in d:
        faults = parse_faults(yaml.safe_dump(d["faults"]))
    out = dict(transport)
    for kind in ("loss", "delay"):
        for k, v in (d.get(kind) or {}).items():
            key = f"{kind}_{k}"
            if key not in out:
                raise ValueError(f"unknown {kind} setting {k!r}")
            try:
                out[key] = ",".join(v) if isinstance(v, list) else type(out[key])(v)
            except (TypeError, ValueError):
                raise ValueError(f"{kind}.{k} = {v!r} is not a {type(out[key]).__name__}") from None
    return faults, out


def transport_fault_active(settings: dict, kind: str, topic: str, t_s: float) -> bool:
    """Whether the 'loss' or 'delay' fault applies to ``topic`` at flight time ``t_s``."""
    return (
        topic in settings[f"{kind}_topics"].split(",")
        and settings[f"{kind}_start_s"] <= t_s < settings[f"{kind}_end_s"]
    )
