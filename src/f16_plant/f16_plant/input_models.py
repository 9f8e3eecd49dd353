"""Strict models (``f16_plant.loading``) of what the plant reads: the initial condition, sensor
faults (scenario ``faults:``, the plant node's ``faults`` parameter, ``/plant/inject``) and
transport faults (``/plant/inject`` ``loss`` / ``delay``). One source of truth for their ranges:
the scenario loader, the offline runner and the plant node all check against these.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from f16_plant.loading import Strict
from f16_plant.sensors import FAULT_KINDS, SAMPLE_NAMES, Fault

# Initial condition (1-g trim) the plant accepts: name -> (default, low, high, description). The
# box is the aircraft's: altitude up to the F-16's 50 000 ft class ceiling, speed from below the
# 1-g stall speed to Mach 0.9 at sea level, CG and weight well beyond the design range.
IC_RANGES: dict[str, tuple[float, float, float, str]] = {
    "altitude_m": (4572.0, 0.0, 15240.0, "trim altitude (m)"),
    "airspeed_mps": (152.4, 60.0, 300.0, "trim true airspeed (m/s)"),
    "gamma_rad": (0.0, -0.5, 0.5, "trim flight-path angle (rad)"),
    "xcg": (0.30, 0.1, 0.5, "CG position (fraction of c-bar)"),
    "weight_factor": (1.0, 0.5, 1.5, "weight / nominal weight"),
}
FAULT_CHANNELS = tuple(n for n in SAMPLE_NAMES if n != "nz_g")   # nz_g is derived from fz
MAX_EXTRA_DELAY_S = 1.0       # a transport delay beyond 1 s (100 frames) is a lost topic, not a delay
MAX_FLIGHT_S = 3600.0         # the plant node's duration_s limit


def ic_range(name: str) -> tuple[float, float]:
    return IC_RANGES[name][1], IC_RANGES[name][2]


class FaultSpec(Strict):
    """One sensor fault, scenario form: channel, kind, start_s (>= 0), duration_s (> 0; omit: to
    the end), value (the bias, the runaway rate per second or the noise standard deviation, in
    the channel's unit; required for those kinds, refused for 'stuck' and 'dropout')."""

    channel: Literal[FAULT_CHANNELS]  # type: ignore[valid-type]
    kind: Literal[FAULT_KINDS]        # type: ignore[valid-type]
    start_s: float = Field(ge=0.0)
    duration_s: float | None = Field(default=None, gt=0.0)
    value: float | None = None

    @model_validator(mode="after")
    def _value_fits_kind(self):
        if self.kind in ("bias", "runaway", "noise") and self.value is None:
            unit = "channel unit per second" if self.kind == "runaway" else "channel unit"
            raise ValueError(f"a {self.kind!r} fault needs a value ({unit})")
        if self.kind in ("stuck", "dropout") and self.value is not None:
            raise ValueError(f"a {self.kind!r} fault takes no value (got {self.value})")
        if self.kind == "noise" and not self.value > 0:
            raise ValueError(f"noise standard deviation must be > 0, got {self.value}")
        return self

    @classmethod
    def of(cls, f: Fault) -> FaultSpec:
        """The spec of a ``Fault`` (its scenario form; ``to_fault`` inverts it)."""
        return cls(channel=f.channel, kind=f.kind, start_s=f.start_s,
                   duration_s=None if math.isinf(f.duration_s) else f.duration_s,
                   value=None if f.kind in ("stuck", "dropout") else f.value)

    def to_fault(self) -> Fault:
        return Fault(self.channel, self.kind, self.start_s,
                     math.inf if self.duration_s is None else self.duration_s,
                     0.0 if self.value is None else self.value)


class _Window(Strict):
    """Sensor topics (their names are the ROS contract's, checked by ``f16_nodes.injection``)
    and a flight-time window [start_s, end_s)."""

    topics: list[str] = Field(default_factory=list)
    start_s: float = Field(default=0.0, ge=0.0)
    end_s: float = Field(default=1e9, gt=0.0)

    @model_validator(mode="after")
    def _ordered(self):
        if not self.start_s < self.end_s:
            raise ValueError(f"start_s ({self.start_s}) must be before end_s ({self.end_s})")
        return self


class LossSpec(_Window):
    """Message loss on sensor topics: each message dropped with ``probability`` (0..1)."""

    probability: float = Field(default=0.0, ge=0.0, le=1.0)


class DelaySpec(_Window):
    """Added latency of sensor topics, ``extra_s`` in [0, 1] s."""

    extra_s: float = Field(default=0.0, ge=0.0, le=MAX_EXTRA_DELAY_S)


class InjectionSpec(Strict):
    """A ``/plant/inject`` message (YAML): any of faults (replaces the sensor faults), loss,
    delay (replace those transport-fault settings)."""

    faults: list[FaultSpec] | None = None
    loss: LossSpec | None = None
    delay: DelaySpec | None = None
