"""Design of one point: trim -> linearise -> synthesis model -> LQRy -> analysis -> tuning.

Target-zero tuning (the thesis' knob, design-reference.md sec. 3.4): every combination of
the tuning lists in design.yaml (CAP target -> omega_z, long-period zero factor, LQ weight
scale, speed penalty) is designed and analysed. A candidate is *feasible* when it meets every
requirement with the tuning buffers added to the margin limits. So that the targets and the gains
vary smoothly over the envelope, one common candidate (feasible at the most points) is used
wherever it is feasible; elsewhere the choice is the feasible candidate whose closed-loop CAP is
nearest ``cap_preferred`` (log distance), ties broken by the larger worst phase margin. With no
feasible candidate the choice minimises the total normalised shortfall of the unbuffered
requirements, and the report lists every one it misses.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from f16_plant.atmosphere import isa1976

from f16_design.analysis import PointAnalysis, analyse
from f16_design.config import DesignConfig
from f16_design.controller import LawPoint, law_point, linear_controller
from f16_design.grid import GridPoint
from f16_design.handling import TargetZeros, n_alpha_g_per_rad, target_zeros
from f16_design.requirements import Check, check_point, total_shortfall
from f16_design.synthesis import (
    PlantModel,
    SynthesisSettings,
    Weights,
    solve_gains,
    synthesis_model,
)
from f16_plant import TrimResult, linearize, nominal, trim


@dataclass(frozen=True)
class Candidate:
    cap_target: float
    a_over_theta2: float
    weight_scale: float
    speed_max_mps: float


@dataclass(frozen=True)
class CandidateResult:
    candidate: Candidate
    feasible: bool
    shortfall: float
    cap: float
    zeta_sp: float
    worst_gain_margin_db: float
    worst_phase_margin_deg: float


@dataclass(frozen=True)
class PointDesign:
    """The chosen design at one grid point and how it was chosen."""

    point: GridPoint
    qbar_pa: float
    mach: float
    static_pressure_pa: float
    alpha_trim_rad: float
    elevator_trim_rad: float
    throttle_trim: float
    n_alpha_g_per_rad: float
    inv_t_theta2_rad_s: float
    candidate: Candidate
    zeros: TargetZeros
    weights: Weights
    law: LawPoint
    analysis: PointAnalysis
    checks: list[Check]
    candidates: list[CandidateResult] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    @property
    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]


def plant_at(point: GridPoint) -> tuple[TrimResult, PlantModel, PlantModel]:
    """Trim and linearise at ``point`` (1-g level flight). Returns (trim, design plant, analysis
    plant): the analysis plant carries the leading-edge flap's automatic schedule as states
    (V, alpha, q, theta, LEF, LEF lead-lag), the design plant is its (V, alpha, q, theta)
    residualisation. (Holding the flap, as Russell's linearisation does, misses it: the flap
    follows alpha in flight and moves the short period by 40 % in frequency.)"""
    params = nominal().with_weight_factor(point.weight_factor).with_xcg(point.xcg)
    tr = trim(params, altitude_m=point.altitude_m, airspeed_mps=point.airspeed_mps)
    full = PlantModel.from_long(linearize(tr, params).longitudinal(include_lef=True), tr.airspeed_mps)
    return tr, full.residualised(), full


def _settings(cfg: DesignConfig, speed_max_mps: float) -> SynthesisSettings:
    return SynthesisSettings(cfg.analysis.actuator_bandwidth_rad_s, cfg.delay_s, cfg.filter_pole_ratio,
                             cfg.speed_term_g_per_mps, cfg.error_max_g, cfg.elevator_max_rad,
                             cfg.lp_crossover_rad_s, speed_max_mps)


def design_candidate(plant: PlantModel, cfg: DesignConfig, cand: Candidate, *, full: bool = True,
                     analysis_plant: PlantModel | None = None
                     ) -> tuple[TargetZeros, Weights, LawPoint, PointAnalysis]:
    """Synthesis, LQRy and law on ``plant`` for one tuning candidate, analysed on
    ``analysis_plant`` (default ``plant``)."""
    n_a = n_alpha_g_per_rad(plant.a, plant.airspeed_mps)
    zs = target_zeros(n_a, cap_target=cand.cap_target, zeta=cfg.tuning.zeta_z,
                      a_over_theta2=cand.a_over_theta2, inv_t_theta2=-float(plant.a[1, 1]))
    st = _settings(cfg, cand.speed_max_mps)
    model = synthesis_model(plant, zs, st)
    w = Weights.bryson(st, cand.weight_scale)
    res = solve_gains(model, w)
    model_zeros = target_zeros(n_a, cap_target=cfg.tuning.cap_preferred, zeta=cfg.tuning.zeta_z,
                               a_over_theta2=1.0, inv_t_theta2=-float(plant.a[1, 1]))
    law = law_point(model, res.k, plant, command_model=model_zeros,
                    speed_term_g_per_mps=cfg.speed_term_g_per_mps,
                    delay_s=cfg.delay_s, actuator_bandwidth_rad_s=st.actuator_bandwidth_rad_s,
                    filter_pole_ratio=cfg.filter_pole_ratio,
                    generator_slow_zeta_min=cfg.generator_slow_zeta_min)
    an = analyse(analysis_plant or plant, linear_controller(law), cfg.analysis, n_alpha=n_a,
                 speed_term_g_per_mps=cfg.speed_term_g_per_mps, full=full)
    return zs, w, law, an


def candidates(cfg: DesignConfig) -> list[Candidate]:
    t = cfg.tuning
    return [Candidate(*c) for c in itertools.product(t.cap_target, t.a_over_theta2, t.weight_scale,
                                                     t.speed_max_mps)]


def _worst(an: PointAnalysis) -> tuple[float, float]:
    gm = min(min(m.gain_increase_db, m.gain_reduction_db) for m in an.margins.values())
    pm = min(m.phase_margin_deg for m in an.margins.values())
    return gm, pm


def evaluate_candidates(point: GridPoint, cfg: DesignConfig) -> list[CandidateResult]:
    """Quick analysis (no disk margin, no step) of every tuning candidate at ``point``."""
    tr, plant, plant_an = plant_at(point)
    req, tun = cfg.requirements, cfg.tuning
    results: list[CandidateResult] = []
    for cand in candidates(cfg):
        try:
            *_, an = design_candidate(plant, cfg, cand, full=False, analysis_plant=plant_an)
        except (ValueError, np.linalg.LinAlgError):   # e.g. an ill-conditioned Riccati problem
            results.append(CandidateResult(cand, False, math.inf, math.nan, math.nan, -math.inf, -math.inf))
            continue
        buffered = check_point(an, req, buffer_gm_db=tun.buffer_gain_margin_db,
                               buffer_pm_deg=tun.buffer_phase_margin_deg, buffer_zeta=tun.buffer_zeta,
                               buffer_cap_ratio=tun.buffer_cap_ratio, include_disk=False)
        plain = check_point(an, req, include_disk=False)
        gm, pm = _worst(an)
        results.append(CandidateResult(cand, all(c.passed for c in buffered), total_shortfall(plain),
                                       an.cap, an.short_period.zeta, gm, pm))
    return results


def preference(r: CandidateResult, cap_preferred: float) -> tuple[float, float]:
    """Sort key among feasible candidates: |log(CAP / preferred)|, then the larger worst PM."""
    d = abs(math.log(r.cap / cap_preferred)) if r.cap > 0 and math.isfinite(r.cap) else math.inf
    return d, -r.worst_phase_margin_deg


def common_candidate(all_results: list[list[CandidateResult]], cap_preferred: float) -> Candidate:
    """The candidate feasible at the most points (ties: the best mean preference), used wherever
    it is feasible so that the targets and gains vary smoothly over the envelope."""
    cands = [r.candidate for r in all_results[0]]
    def score(i: int):
        rs = [res[i] for res in all_results]
        pref = [preference(r, cap_preferred)[0] for r in rs if r.feasible]
        return (-sum(r.feasible for r in rs), float(np.mean(pref)) if pref else math.inf)
    return cands[min(range(len(cands)), key=score)]


def design_point(point: GridPoint, cfg: DesignConfig, *, results: list[CandidateResult] | None = None,
                 preferred: Candidate | None = None) -> PointDesign:
    """Trim, linearise and tune the design at ``point`` (module docstring); ``preferred`` is
    taken if it is feasible here (``common_candidate``)."""
    tr, plant, plant_an = plant_at(point)
    req, tun = cfg.requirements, cfg.tuning
    if results is None:
        results = evaluate_candidates(point, cfg)

    def pref(r: CandidateResult) -> tuple[float, float]:
        return preference(r, tun.cap_preferred)

    feasible = sorted((r for r in results if r.feasible), key=pref)
    feasible.sort(key=lambda r: r.candidate != preferred)          # stable: preferred first
    ranked = feasible + sorted((r for r in results if not r.feasible and math.isfinite(r.shortfall)),
                               key=lambda r: (r.shortfall, pref(r)))
    if not ranked:
        raise ValueError("no tuning candidate could be solved (every Riccati problem failed)")
    best = None
    for r in ranked:                               # full analysis; the disk margin decides last
        zs, w, law, an = design_candidate(plant, cfg, r.candidate, full=True, analysis_plant=plant_an)
        checks = check_point(an, req)
        best = best or (r, zs, w, law, an, checks)
        if all(c.passed for c in checks) or not r.feasible:
            best = (r, zs, w, law, an, checks)
            break
    r, zs, w, law, an, checks = best
    p_s = float(isa1976(point.altitude_m)[1])
    return PointDesign(point, tr.qbar_pa, tr.mach, p_s, tr.alpha_rad, tr.elevator_rad, tr.throttle,
                       n_alpha_g_per_rad(plant.a, plant.airspeed_mps),
                       -float(plant.a[1, 1]), r.candidate, zs, w, law, an, checks, results)


def evaluate_safe(args: tuple[GridPoint, DesignConfig]) -> list[CandidateResult] | str:
    """``evaluate_candidates`` for a process pool: a failure comes back as its reason."""
    point, cfg = args
    try:
        return evaluate_candidates(point, cfg)
    except (ValueError, np.linalg.LinAlgError) as e:   # TrimError, EnvelopeError
        return f"{type(e).__name__}: {e}"


def design_point_safe(args) -> PointDesign | tuple[GridPoint, str]:
    """``design_point`` for a process pool: a failure comes back as (point, reason)."""
    point, cfg, results, preferred = args
    try:
        return design_point(point, cfg, results=results, preferred=preferred)
    except (ValueError, np.linalg.LinAlgError) as e:
        return point, f"{type(e).__name__}: {e}"
