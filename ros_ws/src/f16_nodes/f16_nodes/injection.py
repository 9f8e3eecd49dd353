"""Fault injection of the SIL plant, without ROS: the sensor faults of the scenario format and
the transport faults (message loss, added latency on chosen topics) with their settings and the
parser of a /plant/inject message (YAML ``{faults: [...], loss: {...}, delay: {...}}``)."""

from __future__ import annotations

from f16_plant.input_models import DelaySpec, FaultSpec, InjectionSpec, LossSpec
from f16_plant.loading import InputError, check, parse_yaml
from f16_plant.sensors import Fault
from f16_plant.transport import transport_fault_active  # noqa: F401  (the plant node's import)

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


def parse_faults(text: str, source: str = "parameter faults") -> tuple[Fault, ...]:
    """Sensor faults from a YAML list in the scenario format (``FaultSpec``); InputError naming
    the bad one."""
    d = parse_yaml(text, source) if text.strip() else []
    if not isinstance(d, list):
        raise InputError(f"{source}: must be a YAML list of faults, got {text!r}")
    return tuple(check(FaultSpec, f, f"{source}[{i}]").to_fault() for i, f in enumerate(d))


def parse_dispersion(text: str, source: str = "parameter uncertainty") -> dict[str, float]:
    """A model dispersion from a YAML mapping in the scenario format (``f16_plant.uncertainty``);
    InputError naming the bad term."""
    from f16_plant.uncertainty import check_dispersion

    return check_dispersion(parse_yaml(text, source) if text.strip() else {}, source)


def _known_topics(spec, source: str) -> None:
    from f16_nodes.topics import SENSOR

    bad = [t for t in spec.topics if t not in SENSOR]
    if bad:
        raise InputError(f"{source}: unknown sensor topic(s) {bad} (known: {', '.join(SENSOR)})")


def transport_settings(transport: dict, source: str = "parameters") -> dict:
    """The plant node's flat transport-fault settings (``TRANSPORT_FAULTS`` keys), checked
    against ``LossSpec`` / ``DelaySpec``; InputError naming the bad one."""
    for kind, model in (("loss", LossSpec), ("delay", DelaySpec)):
        d = {k[len(kind) + 1:]: v for k, v in transport.items() if k.startswith(kind + "_")}
        d["topics"] = [t for t in str(d.get("topics", "")).split(",") if t]
        _known_topics(check(model, d, f"{source} {kind}_*"), f"{source} {kind}_topics")
    return transport


def parse_injection(text: str, faults: tuple[Fault, ...], transport: dict) -> tuple[tuple[Fault, ...], dict]:
    """Apply the injection ``text`` (``InjectionSpec`` YAML) to the current sensor faults and
    transport-fault settings; returns the new ones (a block absent from ``text`` keeps its
    settings, a block given replaces them). InputError if malformed."""
    spec = check(InjectionSpec, parse_yaml(text, "/plant/inject") or {}, "/plant/inject")
    if spec.faults is not None:
        faults = tuple(f.to_fault() for f in spec.faults)
    out = dict(transport)
    for kind, block in (("loss", spec.loss), ("delay", spec.delay)):
        if block is None:
            continue
        _known_topics(block, f"/plant/inject: '{kind}.topics'")
        for k, v in block.model_dump().items():
            out[f"{kind}_{k}"] = ",".join(v) if k == "topics" else float(v)
    return faults, out
