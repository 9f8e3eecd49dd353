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
    transport: {loss: {topics, probability, start_s, end_s}, delay: {topics, extra_s, start_s, end_s}}
               message loss / added latency on sensor topics (the SIL link; offline the same)
    estimator: true | {cz_scale, tau_s, order, ...}  fly the AoA estimator's output instead of the vane
    uncertainty: {term: value}  a model dispersion (f16_plant.uncertainty.TERMS: aero scales, moment
               reference shift, inertia, elevator bandwidth / rate, delay_s), flown offline and in the graph
    plant_dt_s (0.005)
    test: {gain_scale (1), extra_delay_s (0)}   hooks for the margin checks on the nonlinear loop
Loading validates every field with the strict models below (``f16_plant.loading``: unknown keys,
coerced types, out-of-range values and impossible relations are refused) and raises
``ScenarioError`` naming the file, the field, the value and what is allowed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from f16_estimator.settings_schema import EstimatorOverrides
from f16_fcs.longitudinal import GAIN_SCALE_RANGE
from f16_plant.input_models import MAX_EXTRA_DELAY_S, MAX_FLIGHT_S, DelaySpec, FaultSpec, LossSpec, ic_range
from f16_plant.loading import InputError, Strict, check, read_yaml
from f16_plant.sensors import Fault
from f16_plant.topic_contract import SENSOR
from f16_plant.transport import NO_TRANSPORT_FAULTS
from pydantic import Field, field_validator, model_validator

SCENARIO_DIR = Path(__file__).resolve().parent / "scenarios"
CHANNELS = ("nz_cmd_g", "stick_force_n", "roll_rate_cmd_rps", "throttle")
KINDS = ("step", "pulse", "ramp", "doublet")


class ScenarioError(InputError):
    """A scenario field is missing or invalid; the message names it (``f16_plant.loading``)."""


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
    transport: dict = field(default_factory=lambda: dict(NO_TRANSPORT_FAULTS))   # flat link settings
    uncertainty: dict = field(default_factory=dict)    # f16_plant.uncertainty: term -> value

    def channel(self, name: str, t) -> np.ndarray:
        out = np.zeros_like(np.asarray(t, dtype=float))
        for s in self.segments:
            if s.channel == name:
                out = out + s.value(t)
        return out

    def uses(self, name: str) -> bool:
        return any(s.channel == name for s in self.segments)


AMPLITUDE_LIMITS = {            # per channel, physical range of one segment's amplitude
    "nz_cmd_g": (-4.0, 8.0),    # g increment: the FCS's -3 / +9 g total limits, from 1 g
    "stick_force_n": (-200.0, 200.0),  # N: beyond any side-stick force sensor's range
    "roll_rate_cmd_rps": (-5.5, 5.5),  # rad/s: the F-16's ~308 deg/s roll-rate command limit
    "throttle": (-1.0, 1.0),    # added to the trim throttle (0..1)
}


def _bounded(name: str, lo: float, hi: float, **kw):
    return Field(ge=lo, le=hi, description=name, **kw)


class InitialModel(Strict):
    altitude_m: float = _bounded("altitude_m", *ic_range("altitude_m"))
    airspeed_mps: float = _bounded("airspeed_mps", *ic_range("airspeed_mps"))
    xcg: float = _bounded("xcg", *ic_range("xcg"), default=0.30)
    weight_factor: float = _bounded("weight_factor", *ic_range("weight_factor"), default=1.0)
    gamma_deg: float = _bounded("gamma_deg", *(math.degrees(x) for x in ic_range("gamma_rad")), default=0.0)


class SegmentModel(Strict):
    channel: Literal[CHANNELS]  # type: ignore[valid-type]
    kind: Literal[KINDS]        # type: ignore[valid-type]
    start_s: float = Field(ge=0.0)
    amplitude: float
    duration_s: float | None = Field(default=None, gt=0.0)

    @model_validator(mode="after")
    def _consistent(self):
        lo, hi = AMPLITUDE_LIMITS[self.channel]
        if not lo <= self.amplitude <= hi:
            raise ValueError(f"amplitude {self.amplitude} of channel {self.channel} outside [{lo}, {hi}]")
        if self.kind == "step" and self.duration_s is not None:
            raise ValueError("a 'step' has no duration_s (use kind 'pulse' for a held input)")
        if self.kind != "step" and self.duration_s is None:
            raise ValueError(f"a {self.kind!r} needs duration_s (> 0 s)")
        return self


class AutothrottleModel(Strict):
    on_s: float | None = Field(default=None, ge=0.0)
    speed_ref_mps: float | None = _bounded("speed_ref_mps", *ic_range("airspeed_mps"), default=None)


class SensorsModel(Strict):
    seed: int = Field(default=0, ge=0, le=2**31 - 1)
    noise: bool = True


class TestHooksModel(Strict):
    gain_scale: float = Field(default=1.0, ge=GAIN_SCALE_RANGE[0], le=GAIN_SCALE_RANGE[1])
    extra_delay_s: float = Field(default=0.0, ge=0.0, le=MAX_EXTRA_DELAY_S)


class TransportModel(Strict):
    """Transport faults of the sensor link (``f16_plant.transport``); topics from the contract."""

    loss: LossSpec | None = None
    delay: DelaySpec | None = None

    @model_validator(mode="after")
    def _known_topics(self):
        for kind in ("loss", "delay"):
            bad = [t for t in (getattr(self, kind).topics if getattr(self, kind) else []) if t not in SENSOR]
            if bad:
                raise ValueError(f"{kind}.topics: unknown sensor topic(s) {bad} (known: {', '.join(SENSOR)})")
        return self

    def settings(self) -> dict:
        """The flat settings of ``TransportLink`` (the plant node's ``TRANSPORT_FAULTS`` keys)."""
        out = dict(NO_TRANSPORT_FAULTS)
        for kind in ("loss", "delay"):
            block = getattr(self, kind)
            if block is not None:
                for k, v in block.model_dump().items():
                    out[f"{kind}_{k}"] = ",".join(v) if k == "topics" else float(v)
        return out


class ScenarioModel(Strict):
    """The scenario file (module docstring); relations: every input and fault starts before the
    end of the flight, plant_dt_s divides the 10 ms frame."""

    schema_version: Literal[1]
    name: str = Field(min_length=1)
    description: str = ""
    tags: list[str] = Field(default_factory=list)
    duration_s: float = Field(gt=0.0, le=MAX_FLIGHT_S)
    initial: InitialModel
    inputs: list[SegmentModel] = Field(default_factory=list)
    faults: list[FaultSpec] = Field(default_factory=list)
    autothrottle: AutothrottleModel = AutothrottleModel()
    sensors: SensorsModel = SensorsModel()
    transport: TransportModel = TransportModel()
    estimator: EstimatorOverrides | None = None
    uncertainty: dict[str, float] = Field(default_factory=dict)

    @field_validator("uncertainty")
    @classmethod
    def _dispersion(cls, v):
        from f16_plant.uncertainty import check_dispersion

        try:
            return check_dispersion(v, "uncertainty")
        except InputError as e:
            raise ValueError(str(e).removeprefix("uncertainty: ")) from None

    @field_validator("estimator", mode="before")
    @classmethod
    def _estimator_switch(cls, v):
        """``true``: the estimator with its file's settings; ``false`` / omitted: the vane."""
        return {} if v is True else (None if v is False else v)
    plant_dt_s: float = Field(default=0.005, ge=1e-4, le=0.01)
    test: TestHooksModel = TestHooksModel()

    @model_validator(mode="after")
    def _relations(self):
        for what, items in (("inputs", self.inputs), ("faults", self.faults)):
            for i, x in enumerate(items):
                if x.start_s >= self.duration_s:
                    raise ValueError(f"{what}[{i}] starts at {x.start_s} s, after the end of the flight "
                                     f"(duration_s {self.duration_s})")
        if abs(round(0.01 / self.plant_dt_s) * self.plant_dt_s - 0.01) > 1e-12:
            raise ValueError(f"plant_dt_s {self.plant_dt_s} must divide the 10 ms controller frame")
        return self


def parse(d, source: str = "") -> Scenario:
    """A ``Scenario`` from the parsed file ``d`` (``ScenarioModel``); ScenarioError naming the
    source, the field and the value otherwise."""
    try:
        m = check(ScenarioModel, d, source)
    except InputError as e:
        raise ScenarioError(str(e)) from None
    ini, at = m.initial, m.autothrottle
    segs = tuple(Segment(s.channel, s.kind, s.start_s, s.amplitude, s.duration_s or 0.0) for s in m.inputs)
    est = None if m.estimator is None else m.estimator.given()
    return Scenario(m.name, m.description, m.duration_s, ini.altitude_m, ini.airspeed_mps, ini.xcg,
                    ini.weight_factor, math.radians(ini.gamma_deg), segs,
                    math.inf if at.on_s is None else at.on_s, at.speed_ref_mps,
                    tuple(f.to_fault() for f in m.faults), m.sensors.seed, m.sensors.noise, m.plant_dt_s,
                    m.test.gain_scale, m.test.extra_delay_s, source, tuple(m.tags), est,
                    m.transport.settings(), dict(m.uncertainty))


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate one scenario file; a bare name is looked up in the shipped set."""
    p = Path(path)
    if not p.exists() and (SCENARIO_DIR / f"{path}.yaml").exists():
        p = SCENARIO_DIR / f"{path}.yaml"
    if not p.is_file():
        raise ScenarioError(f"{path}: no such scenario file (shipped: {', '.join(shipped())})")
    try:
        return parse(read_yaml(p, "scenario file"), str(p))
    except InputError as e:
        raise ScenarioError(str(e)) from None


def shipped() -> list[str]:
    return sorted(f.stem for f in SCENARIO_DIR.glob("*.yaml"))
