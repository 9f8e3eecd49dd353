"""The scenario file contract (YAML, ``schema_version: 1``), shared by the offline runner and the
ROS scenario node.

    name, description, duration_s
    initial: {altitude_m, airspeed_mps, xcg, weight_factor, gamma_deg (0)}  1-g trim to start from
    inputs: list of segments, summed per channel:
        {channel, kind, start_s, amplitude, duration_s (pulse / ramp / doublet half-width)}
        channel: nz_cmd_g (g increment), stick_force_n (N, pull +; overrides nz_cmd_g when given),
                 roll_rate_cmd_rps, throttle (added to the trim throttle)
        kind: step | pulse (for duration_s) | ramp (0 -> amplitude over duration_s, then held)
              | doublet (+amplitude for duration_s, then -amplitude for duration_s)
    autothrottle: {on_s: time it switches on (omit: off), speed_ref_mps (omit: speed then)}
    faults: [{channel (a sensor channel), kind: stuck|bias|runaway|noise|dropout, start_s,
              duration_s (omit: to the end), value}]
    sensors: {seed (0), noise (true)}
    estimator: true | {cz_scale, tau_s, order, ...}  fly the AoA estimator's output instead of the vane
    plant_dt_s (0.005)
    test: {gain_scale (1), extra_delay_s (0)}   hooks for the margin checks on the nonlinear loop
Loading validates every field and raises ``ScenarioError`` naming it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from f16_plant.sensors import FAULT_KINDS, SAMPLE_NAMES, Fault

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
CHANNELS = ("nz_cmd_g", "stick_force_n", "roll_rate_cmd_rps", "throttle")
KINDS = ("step", "pulse", "ramp", "doublet")


class ScenarioError(ValueError):
    """A scenario field is missing or invalid; the message names it."""


@dataclass(frozen=True)
class Segment:
    channel: str
    kind: str
    start_s: float
    amplitude: float
    duration_s: float = 0.0

    def value(self, t: np.ndarray | float):
        t = np.asarray(t, dtype=float)
        s, a, d = self.start_s, self.amplitude, self.duration_s
        if self.kind == "step":
            return np.where(t >= s, a, 0.0)
        if self.kind == "pulse":
            return np.where((t >= s) & (t < s + d), a, 0.0)
        if self.kind == "ramp":
            return a * np.clip((t - s) / d, 0.0, 1.0)
        return np.where((t >= s) & (t < s + d), a, 0.0) - np.where((t >= s + d) & (t < s + 2 * d), a, 0.0)


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    duration_s: float
    altitude_m: float
    airspeed_mps: float
    xcg: float
    weight_factor: float
    gamma_rad: float
    segments: tuple[Segment, ...]
    autothrottle_on_s: float = math.inf
    speed_ref_mps: float | None = None
    faults: tuple[Fault, ...] = ()
    seed: int = 0
    noise: bool = True
    plant_dt_s: float = 0.005
    gain_scale: float = 1.0
    extra_delay_s: float = 0.0
    source: str = ""
    tags: tuple[str, ...] = field(default=())
    estimator: dict | None = None          # None: the law flies the vane; else AoaEstimator overrides

    def channel(self, name: str, t) -> np.ndarray:
        out = np.zeros_like(np.asarray(t, dtype=float))
        for s in self.segments:
            if s.channel == name:
                out = out + s.value(t)
        return out

    def uses(self, name: str) -> bool:
        return any(s.channel == name for s in self.segments)


def _num(d: dict, key: str, where: str, *, default=None, positive=False, allow_inf=False) -> float:
    if key not in d:
        if default is None:
            raise ScenarioError(f"missing key {where + key!r}")
        return default
    try:
        x = float(d[key])
    except (TypeError, ValueError):
        raise ScenarioError(f"{where + key!r} must be a number, got {d[key]!r}") from None
    if math.isnan(x) or (math.isinf(x) and not allow_inf):
        raise ScenarioError(f"{where + key!r} must be finite, got {d[key]!r}")
    if positive and not x > 0:
        raise ScenarioError(f"{where + key!r} must be positive, got {d[key]!r}")
    return x


def parse(d: dict, source: str = "") -> Scenario:
    if not isinstance(d, dict) or d.get("schema_version") != 1:
        raise ScenarioError("schema_version must be 1")
    if not isinstance(d.get("name"), str):
        raise ScenarioError("missing key 'name'")
    ini = d.get("initial")
    if not isinstance(ini, dict):
        raise ScenarioError("missing key 'initial'")
    segs = []
    for i, s in enumerate(d.get("inputs", []) or []):
        w = f"inputs[{i}]."
        if not isinstance(s, dict):
            raise ScenarioError(f"'inputs[{i}]' must be a mapping")
        if s.get("channel") not in CHANNELS:
            raise ScenarioError(f"'{w}channel' must be one of {CHANNELS}, got {s.get('channel')!r}")
        if s.get("kind") not in KINDS:
            raise ScenarioError(f"'{w}kind' must be one of {KINDS}, got {s.get('kind')!r}")
        needs_d = s["kind"] != "step"
        segs.append(Segment(s["channel"], s["kind"], _num(s, "start_s", w), _num(s, "amplitude", w),
                            _num(s, "duration_s", w, positive=True) if needs_d else 0.0))
    faults = []
    for i, f in enumerate(d.get("faults", []) or []):
        w = f"faults[{i}]."
        got = f.get("channel") if isinstance(f, dict) else f
        if not isinstance(f, dict) or got not in SAMPLE_NAMES:
            raise ScenarioError(f"'{w}channel' must be a sensor channel, got {got!r}")
        if f.get("kind") not in FAULT_KINDS:
            raise ScenarioError(f"'{w}kind' must be one of {FAULT_KINDS}, got {f.get('kind')!r}")
        try:
            faults.append(Fault(f["channel"], f["kind"], _num(f, "start_s", w),
                                _num(f, "duration_s", w, default=math.inf, positive=True, allow_inf=True),
                                _num(f, "value", w, default=0.0)))
        except ValueError as e:
            raise ScenarioError(f"'{w[:-1]}': {e}") from None
    at = d.get("autothrottle") or {}
    sens = d.get("sensors") or {}
    test = d.get("test") or {}
    xcg = _num(ini, "xcg", "initial.", default=0.30)
    wf = _num(ini, "weight_factor", "initial.", default=1.0, positive=True)
    if not 0.0 <= xcg <= 1.0:
        raise ScenarioError(f"'initial.xcg' must be in [0, 1] (fraction of c-bar), got {xcg}")
    dt = _num(d, "plant_dt_s", "", default=0.005, positive=True)
    if dt > 0.01 or abs(round(0.01 / dt) * dt - 0.01) > 1e-12:
        raise ScenarioError(f"'plant_dt_s' must divide the 10 ms controller frame, got {dt}")
    return Scenario(d["name"], str(d.get("description", "")), _num(d, "duration_s", "", positive=True),
                    _num(ini, "altitude_m", "initial."), _num(ini, "airspeed_mps", "initial.", positive=True),
                    xcg, wf, math.radians(_num(ini, "gamma_deg", "initial.", default=0.0)), tuple(segs),
                    _num(at, "on_s", "autothrottle.", default=math.inf, allow_inf=True),
                    _num(at, "speed_ref_mps", "autothrottle.", positive=True)
                    if "speed_ref_mps" in at else None,
                    tuple(faults), int(_num(sens, "seed", "sensors.", default=0.0)),
                    bool(sens.get("noise", True)),
                    dt, _num(test, "gain_scale", "test.", default=1.0, positive=True),
                    _num(test, "extra_delay_s", "test.", default=0.0), source,
                    tuple(str(t) for t in d.get("tags", []) or []), _estimator(d.get("estimator")))


def _estimator(e) -> dict | None:
    if e is None or e is False:
        return None
    if e is True:
        return {}
    if not isinstance(e, dict):
        raise ScenarioError(f"'estimator' must be true, false or a mapping of settings, got {e!r}")
    allowed = {"order", "tau_s", "zeta", "cz_scale", "bias_time_s", "fade_s", "lookback_s"}
    bad = set(e) - allowed
    if bad:
        raise ScenarioError(f"'estimator' has unknown settings {sorted(bad)} (allowed: {sorted(allowed)})")
    return {k: (int(v) if k == "order" else _num(e, k, "estimator.", positive=True)) for k, v in e.items()}


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate one scenario file; a bare name is looked up in the shipped set."""
    p = Path(path)
    if not p.exists() and (SCENARIO_DIR / f"{path}.yaml").exists():
        p = SCENARIO_DIR / f"{path}.yaml"
    if not p.is_file():
        raise ScenarioError(f"{path}: no such scenario file (shipped: {', '.join(shipped())})")
    try:
        return parse(yaml.safe_load(p.read_text()), str(p))
    except ScenarioError as e:
        raise ScenarioError(f"{p}: {e}") from None


def shipped() -> list[str]:
    return sorted(f.stem for f in SCENARIO_DIR.glob("*.yaml"))
