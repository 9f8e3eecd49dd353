"""Strict models (``f16_plant.loading``) of the design inputs: the design settings
(``config/design.yaml``) and the design grid (``config/design_grid.yaml``). Every key required
unless a default is shown; ranges are the physically or numerically meaningful ones (delay and
bandwidths positive, Pade order >= 3, the grid inside the aero database's Mach 0.6, lists
strictly increasing, ranges ordered)."""

from __future__ import annotations

from typing import Annotated, Literal

from f16_plant.loading import Strict
from pydantic import AfterValidator, Field, model_validator

Positive = Annotated[float, Field(gt=0.0)]
NonNeg = Annotated[float, Field(ge=0.0)]


def _increasing(v: list[float]) -> list[float]:
    if any(b <= a for a, b in zip(v, v[1:])):
        raise ValueError(f"must increase strictly, got {v}")
    return v


def _ordered_pair(v: list[float]) -> list[float]:
    if not v[0] < v[1]:
        raise ValueError(f"must be [low, high] with low < high, got {v}")
    return v


Pair = Annotated[list[Positive], Field(min_length=2, max_length=2), AfterValidator(_ordered_pair)]
Choices = Annotated[list[Positive], Field(min_length=1), AfterValidator(_increasing)]


class SynthesisBlock(Strict):
    delay_s: float = Field(ge=0.0, le=0.5)
    filter_pole_ratio: float = Field(gt=1.0, le=20.0)
    speed_term_g_per_mps: float = Field(lt=0.0, ge=-0.1)   # < 0: stable stick force per knot
    error_max_g: Positive
    elevator_max_deg: float = Field(gt=0.0, le=25.0)
    lp_crossover_rad_s: Positive
    generator_slow_zeta_min: float = Field(ge=0.0, lt=1.0)
    generator_slow_decay_min_per_s: float = Field(ge=0.0, le=0.05)


class SensorBlock(Strict):
    kind: Literal["none", "first_order", "second_order"]
    bandwidth_rad_s: Positive | None = None
    zeta: float | None = Field(default=None, gt=0.0, le=2.0)

    @model_validator(mode="after")
    def _needs(self):
        if self.kind != "none" and self.bandwidth_rad_s is None:
            raise ValueError(f"a {self.kind} sensor needs bandwidth_rad_s")
        if self.kind == "second_order" and self.zeta is None:
            raise ValueError("a second_order sensor needs zeta")
        return self


class SensorsBlock(Strict):
    vt_mps: SensorBlock
    alpha_rad: SensorBlock
    q_rps: SensorBlock
    theta_rad: SensorBlock
    nz_g: SensorBlock


class AnalysisBlock(Strict):
    pade_order: int = Field(ge=3, le=12)
    omega_min_rad_s: Positive
    omega_max_rad_s: Positive
    omega_points: int = Field(ge=10, le=100000)
    step_duration_s: float = Field(gt=0.0, le=600.0)
    step_dt_s: float = Field(gt=0.0, le=0.1)
    stick_force_per_g_lbf: Positive
    sensors: SensorsBlock

    @model_validator(mode="after")
    def _band(self):
        if not self.omega_min_rad_s < self.omega_max_rad_s:
            raise ValueError(f"omega_min_rad_s ({self.omega_min_rad_s}) must be below omega_max_rad_s "
                             f"({self.omega_max_rad_s})")
        if self.step_duration_s / self.step_dt_s > 1e6:
            raise ValueError("step_duration_s / step_dt_s exceeds 1e6 samples")
        return self


class RequirementsBlock(Strict):
    gain_margin_db: Positive
    phase_margin_deg: float = Field(gt=0.0, lt=180.0)
    disk_gain_margin_db: Positive
    zeta_sp: Pair
    cap: Pair
    phugoid_zeta_min: NonNeg
    stability_real_max_1_s: float = Field(le=0.0)


class TuningBlock(Strict):
    cap_target: Choices
    zeta_z: Positive
    a_over_theta2: Choices
    weight_scale: Choices
    speed_max_mps: Choices
    cap_preferred: Positive
    buffer_gain_margin_db: NonNeg
    buffer_phase_margin_deg: NonNeg
    buffer_zeta: NonNeg
    buffer_cap_ratio: float = Field(ge=1.0)
    alpha_breaks_deg: list[Annotated[float, Field(gt=0.0, lt=45.0)]] = Field(default_factory=list)
    alpha_break_partner_deg: float = Field(default=0.1, gt=0.0, le=2.0)
    alpha_break_window_deg: float = Field(default=2.0, gt=0.0, le=10.0)


class ClearanceBlock(Strict):
    altitude_m: Pair
    mach: Pair
    xcg: Pair
    weight_factor: Pair
    trim_alpha_max_deg: float = Field(gt=0.0, le=45.0)
    points: int = Field(ge=1, le=100000)
    seed: int = Field(ge=0)

    @model_validator(mode="after")
    def _database(self):
        if self.mach[1] > 0.6:
            raise ValueError(f"mach must stay within the aero database (<= 0.6), got {self.mach}")
        return self


class DesignFile(Strict):
    schema_version: Literal[1]
    synthesis: SynthesisBlock
    analysis: AnalysisBlock
    requirements: RequirementsBlock
    tuning: TuningBlock
    clearance: ClearanceBlock | None = None


class GridFile(Strict):
    """The design grid: breakpoints (strictly increasing) and the 1-g trim-alpha limit above
    which a node is not designed (filled from its neighbours)."""

    schema_version: Literal[1]
    altitude_m: Annotated[list[float], Field(min_length=1), AfterValidator(_increasing)]
    mach: Annotated[list[Annotated[float, Field(gt=0.0, le=0.6)]], Field(min_length=1),
                    AfterValidator(_increasing)]
    xcg: Annotated[list[Annotated[float, Field(ge=0.0, le=1.0)]], Field(min_length=1),
                   AfterValidator(_increasing)]
    weight_factor: Choices
    trim_alpha_max_deg: float = Field(gt=0.0, le=45.0)

