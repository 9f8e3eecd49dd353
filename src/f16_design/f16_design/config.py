"""Load and validate ``config/design.yaml`` (synthesis, analysis, requirements, tuning)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from f16_plant.units import LBF

from f16_design.analysis import AnalysisSettings, SensorSpec
from f16_design.controller import MEASUREMENTS
from f16_design.grid import GridPoint

DEFAULT_DESIGN = Path(__file__).resolve().parent / "config" / "design.yaml"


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
    analysis: AnalysisSettings
    requirements: Requirements
    tuning: Tuning
    source: str
    clearance: ClearanceSettings | None = None


class ConfigError(ValueError):
    """A design config field is missing or invalid; the message names it."""


def _get(d: dict, path: str):
    cur = d
    for key in path.split("."):
        if not isinstance(cur, dict) or key not in cur:
            raise ConfigError(f"missing key {path!r}")
        cur = cur[key]
    return cur


def _num(d: dict, path: str, *, positive: bool = True, allow_negative: bool = False) -> float:
    v = _get(d, path)
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise ConfigError(f"{path!r} must be a number, got {v!r}") from None
    if not math.isfinite(x) or (positive and not allow_negative and x <= 0):
        raise ConfigError(f"{path!r} must be a finite positive number, got {v!r}")
    return x


def _list(d: dict, path: str, n: int | None = None) -> tuple[float, ...]:
    v = _get(d, path)
    a = np.asarray(v, dtype=float) if isinstance(v, list) else np.asarray([v], dtype=float)
    if a.ndim != 1 or a.size == 0 or (n is not None and a.size != n) or not np.all(np.isfinite(a)):
        want = f"{n} numbers" if n else "a non-empty list of numbers"
        raise ConfigError(f"{path!r} must be {want}, got {v!r}")
    if np.any(a <= 0):
        raise ConfigError(f"{path!r} entries must be positive, got {v!r}")
    return tuple(float(x) for x in a)


def _range(d: dict, path: str) -> tuple[float, float]:
    lo, hi = _list(d, path, 2)
    if not lo < hi:
        raise ConfigError(f"{path!r} must be [low, high] with low < high, got {[lo, hi]}")
    return lo, hi


def _cap_ratio(d: dict) -> float:
    r = _num(d, "tuning.buffer_cap_ratio")
    if r < 1.0:
        raise ConfigError(f"'tuning.buffer_cap_ratio' must be >= 1, got {r}")
    return r


def _stability_limit(d: dict) -> float:
    stab = _num(d, "requirements.stability_real_max_1_s", allow_negative=True)
    if stab > 0:
        raise ConfigError(f"'requirements.stability_real_max_1_s' must be <= 0 1/s, got {stab}")
    return stab


def _clearance(d: dict) -> ClearanceSettings:
    n = _num(d, "clearance.points")
    seed = _get(d, "clearance.seed")
    if n != int(n) or not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise ConfigError("'clearance.points' and 'clearance.seed' must be non-negative integers")
    mach = _range(d, "clearance.mach")
    if mach[1] > 0.6:
        raise ConfigError(f"'clearance.mach' must stay within the aero database (<= 0.6), got {list(mach)}")
    return ClearanceSettings(_range(d, "clearance.altitude_m"), mach, _range(d, "clearance.xcg"),
                             _range(d, "clearance.weight_factor"), _num(d, "clearance.trim_alpha_max_deg"),
                             int(n), seed)


def load_design_config(path: str | Path = DEFAULT_DESIGN, *, actuator_bandwidth_rad_s: float
                       ) -> DesignConfig:
    """Parse ``path``; the actuator bandwidth comes from the aircraft data (f16_plant), not here."""
    d = yaml.safe_load(Path(path).read_text())
    if not isinstance(d, dict) or d.get("schema_version") != 1:
        raise ConfigError(f"{path}: schema_version must be 1")
    try:
        sensors = {}
        for name in MEASUREMENTS:
            s = _get(d, f"analysis.sensors.{name}")
            kind = s.get("kind") if isinstance(s, dict) else None
            if kind not in ("none", "first_order", "second_order"):
                raise ConfigError(f"'analysis.sensors.{name}.kind' must be none, first_order or "
                                  f"second_order, got {kind!r}")
            bw = _num(d, f"analysis.sensors.{name}.bandwidth_rad_s") if kind != "none" else math.inf
            zeta = _num(d, f"analysis.sensors.{name}.zeta") if kind == "second_order" else 0.7
            sensors[name] = SensorSpec(kind, bw, zeta)
        npts = int(_num(d, "analysis.omega_points"))
        w = np.logspace(math.log10(_num(d, "analysis.omega_min_rad_s")),
                        math.log10(_num(d, "analysis.omega_max_rad_s")), npts)
        pade = int(_num(d, "analysis.pade_order"))
        if pade < 3:
            raise ConfigError("'analysis.pade_order' must be at least 3")
        delay = _num(d, "synthesis.delay_s")
        analysis = AnalysisSettings(actuator_bandwidth_rad_s, delay, pade, sensors, w,
                                    _num(d, "analysis.step_duration_s"), _num(d, "analysis.step_dt_s"),
                                    _num(d, "analysis.stick_force_per_g_lbf") * LBF)
        req = Requirements(_num(d, "requirements.gain_margin_db"),
                           _num(d, "requirements.phase_margin_deg"),
                           _num(d, "requirements.disk_gain_margin_db"),
                           _list(d, "requirements.zeta_sp", 2), _list(d, "requirements.cap", 2),
                           _num(d, "requirements.phugoid_zeta_min"), _stability_limit(d))
        tun = Tuning(_list(d, "tuning.cap_target"), _num(d, "tuning.zeta_z"),
                     _list(d, "tuning.a_over_theta2"), _list(d, "tuning.weight_scale"),
                     _list(d, "tuning.speed_max_mps"), _num(d, "tuning.cap_preferred"),
                     _num(d, "tuning.buffer_gain_margin_db", positive=False),
                     _num(d, "tuning.buffer_phase_margin_deg", positive=False),
                     _num(d, "tuning.buffer_zeta", positive=False), _cap_ratio(d))
        c_v = _num(d, "synthesis.speed_term_g_per_mps", allow_negative=True)
        if c_v >= 0:
            raise ConfigError("'synthesis.speed_term_g_per_mps' must be negative (stable stick "
                              "force per knot: pull to fly slower)")
        clear = _clearance(d) if "clearance" in d else None
        return DesignConfig(delay, _num(d, "synthesis.filter_pole_ratio"), c_v,
                            _num(d, "synthesis.error_max_g"),
                            math.radians(_num(d, "synthesis.elevator_max_deg")),
                            _num(d, "synthesis.lp_crossover_rad_s"),
                            _num(d, "synthesis.generator_slow_zeta_min"), analysis, req, tun, str(path),
                            clear)
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None
