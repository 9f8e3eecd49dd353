"""Strict model (``f16_plant.loading``) of the FCS settings file ``config/fcs.yaml``: SI units and
radians, every block and key required, ranges physical (gains positive, the bank-hold pitch
below 90 deg, limits ordered). ``f16_fcs.fcs.load_fcs_config`` builds the FCS's settings from it."""

from __future__ import annotations

import math
from typing import Literal

from f16_plant.loading import Interval, Strict
from pydantic import Field, model_validator

Pos = Field(gt=0.0)


class Range(Interval):
    """Validity range [low, high] of one measurement (its unit), written [low, high]."""

    @model_validator(mode="before")
    @classmethod
    def _from_list(cls, v):
        if isinstance(v, list) and len(v) == 2:
            return {"low": v[0], "high": v[1]}
        raise ValueError(f"must be a list [low, high], got {v!r}")


class ValidRanges(Strict):
    vt_mps: Range
    alpha_rad: Range
    q_rps: Range
    theta_rad: Range
    nz_g: Range
    ps_pa: Range
    mach: Range
    p_rps: Range
    r_rps: Range
    phi_rad: Range
    beta_rad: Range


class LateralFile(Strict):
    k_p: float = Pos
    k_phi: float = Pos
    k_r: float = Pos
    washout_s: float = Pos
    k_beta: float = Field(ge=0.0)
    bank_hold_pitch_rad: float = Field(gt=0.0, le=math.pi / 2)
    qbar_ref_pa: float = Pos
    gain_scale_max: float = Field(ge=1.0, le=100.0)


class AutothrottleFile(Strict):
    k_p_per_mps: float = Pos
    k_i_per_m: float = Field(ge=0.0)


class ProtectionFile(Strict):
    alpha_limit_rad: float = Field(ge=math.radians(5.0), le=math.radians(40.0))
    nz_max_g: float = Field(gt=1.0, le=12.0)
    nz_min_g: float = Field(ge=-6.0, lt=1.0)
    design_weight_factor: float = Field(ge=0.5, le=2.0)
    alpha_gain_g_per_rad: float = Field(ge=0.0, le=50.0)
    alpha_lead_s: float = Field(ge=0.0, le=1.0)
    alpha_onset_rad: float = Field(ge=0.0, le=math.radians(10.0))


class LongitudinalFile(Strict):
    speed_term_limit_g: float = Field(gt=0.0, le=1.0)
    trim_speed_band_mps: float = Field(ge=0.0, le=100.0)


class FcsFile(Strict):
    schema_version: Literal[1]
    rate_hz: float = Field(ge=20.0, le=1000.0)
    reschedule_s: float = Field(gt=0.0, le=10.0)
    longitudinal: LongitudinalFile
    lateral: LateralFile
    protection: ProtectionFile
    autothrottle: AutothrottleFile
    valid_ranges: ValidRanges

    @model_validator(mode="after")
    def _reschedule_at_most_every_frame(self):
        if self.reschedule_s < 1.0 / self.rate_hz - 1e-12:
            raise ValueError(f"reschedule_s {self.reschedule_s} is shorter than one frame (1 / rate_hz = "
                             f"{1.0 / self.rate_hz:g} s)")
        return self
