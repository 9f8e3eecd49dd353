"""Load and validate ``config/design.yaml`` (synthesis, analysis, requirements, tuning)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from f16_plant.loading import InputError
from f16_plant.units import LBF

from f16_design.analysis import AnalysisSettings, SensorSpec
from f16_design.controller import MEASUREMENTS
from f16_design.grid import GridPoint
from f16_design.paths import DEFAULT_DESIGN


@dataclass(frozen=True)
class Requirements:
    gain_margin_db: float
    phase_margin_deg: float
    disk_gain_margin_db: float
    zeta_sp: tuple[float, float]
    cap: tuple[float, float]
    phugoid_zeta_min: float
    stability_real_max_1_s: float


@dataclass(frozen=True)
class Tuning:
    cap_target: tuple[float, ...]
    zeta_z: float
    a_over_theta2: tuple[float, ...]
    weight_scale: tuple[float, ...]
    speed_max_mps: tuple[float, ...]
    cap_preferred: float
    buffer_gain_margin_db: float
    buffer_phase_margin_deg: float
    buffer_zeta: float
    buffer_cap_ratio: float
    alpha_breaks_deg: tuple[float, ...] = ()   # see design.yaml 'tuning' and design.break_partners
    alpha_break_partner_deg: float = 0.1
    alpha_break_window_deg: float = 2.0


@dataclass(frozen=True)
class ClearanceSettings:
    """The clearance box (SI) and sample."""

    altitude_m: tuple[float, float]
    mach: tuple[float, float]
    xcg: tuple[float, float]
    weight_factor: tuple[float, float]
    trim_alpha_max_deg: float
    points: int
    seed: int

    def draw(self, rng: np.random.Generator, n: int) -> list[GridPoint]:
        """``n`` uniform draws in the box, in a fixed order (reproducible by seed)."""
        u = rng.random((n, 4))
        lo = np.array([self.altitude_m[0], self.mach[0], self.xcg[0], self.weight_factor[0]])
        hi = np.array([self.altitude_m[1], self.mach[1], self.xcg[1], self.weight_factor[1]])
        x = lo + u * (hi - lo)
        return [GridPoint(*map(float, r)) for r in x]


@dataclass(frozen=True)
class DesignConfig:
    """Everything of design.yaml; the synthesis part in SI (elevator_max_rad)."""

    delay_s: float
    filter_pole_ratio: float
    speed_term_g_per_mps: float
    error_max_g: float
    elevator_max_rad: float
    lp_crossover_rad_s: float
    generator_slow_zeta_min: float
    generator_slow_decay_min_per_s: float
    analysis: AnalysisSettings
    requirements: Requirements
    tuning: Tuning
    source: str
    clearance: ClearanceSettings | None = None


class ConfigError(InputError):
    """A design config field is missing or invalid; the message names it."""


def load_design_config(path: str | Path = DEFAULT_DESIGN, *, actuator_bandwidth_rad_s: float
                       ) -> DesignConfig:
    """Parse ``path`` (``f16_design.config_schema.DesignFile``; ConfigError naming the file, the
    field and the value); the actuator bandwidth comes from the aircraft data (f16_plant)."""
    from f16_plant.loading import load

    from f16_design.config_schema import DesignFile

    try:
        f = load(path, DesignFile, "design settings file")
    except InputError as e:
        raise ConfigError(str(e)) from None
    sy, an, rq, tu = f.synthesis, f.analysis, f.requirements, f.tuning
    sensors = {}
    for name in MEASUREMENTS:
        s = getattr(an.sensors, name)
        sensors[name] = SensorSpec(s.kind, math.inf if s.kind == "none" else s.bandwidth_rad_s,
                                   s.zeta if s.kind == "second_order" else 0.7)
    w = np.logspace(math.log10(an.omega_min_rad_s), math.log10(an.omega_max_rad_s), an.omega_points)
    analysis = AnalysisSettings(actuator_bandwidth_rad_s, sy.delay_s, an.pade_order, sensors, w,
                                an.step_duration_s, an.step_dt_s, an.stick_force_per_g_lbf * LBF)
    req = Requirements(rq.gain_margin_db, rq.phase_margin_deg, rq.disk_gain_margin_db, tuple(rq.zeta_sp),
                       tuple(rq.cap), rq.phugoid_zeta_min, rq.stability_real_max_1_s)
    tun = Tuning(tuple(tu.cap_target), tu.zeta_z, tuple(tu.a_over_theta2), tuple(tu.weight_scale),
                 tuple(tu.speed_max_mps), tu.cap_preferred, tu.buffer_gain_margin_db,
                 tu.buffer_phase_margin_deg, tu.buffer_zeta, tu.buffer_cap_ratio, tuple(tu.alpha_breaks_deg),
                 tu.alpha_break_partner_deg, tu.alpha_break_window_deg)
    c = f.clearance
    clear = None if c is None else ClearanceSettings(tuple(c.altitude_m), tuple(c.mach), tuple(c.xcg),
                                                     tuple(c.weight_factor), c.trim_alpha_max_deg,
                                                     c.points, c.seed)
    return DesignConfig(sy.delay_s, sy.filter_pole_ratio, sy.speed_term_g_per_mps, sy.error_max_g,
                        math.radians(sy.elevator_max_deg), sy.lp_crossover_rad_s, sy.generator_slow_zeta_min,
                        sy.generator_slow_decay_min_per_s, analysis, req, tun, str(path), clear)
