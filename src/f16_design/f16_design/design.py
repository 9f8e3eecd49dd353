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
    error: str = ""                    # why the candidate could not be designed, if it could not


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
    nz_trim_g: float                          # the accelerometer in the trim (g): the law's 1-g reference
    n_alpha_g_per_rad: float
    inv_t_theta2_rad_s: float
    candidate: Candidate
    zeros: TargetZeros
    weights: Weights
    law: LawPoint
    analysis: PointAnalysis
    checks: list[Check]
    candidates: list[CandidateResult] = field(default_factory=list)
    designed_on: GridPoint | None = None      # the break partner whose plant the law is designed on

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
                     analysis_plant: PlantModel | None = None, generator_plant: PlantModel | None = None
                     ) -> tuple[TargetZeros, Weights, LawPoint, PointAnalysis]:
    """Synthesis, LQRy and law on ``plant`` for one tuning candidate, analysed on
    ``analysis_plant`` (default ``plant``); the command generator and the command model invert
    ``generator_plant`` (default ``plant``: a break partner's node keeps its own, see
    ``break_partners``)."""
    zs = target_zeros(n_alpha_g_per_rad(plant.a, plant.airspeed_mps), cap_target=cand.cap_target,
                      zeta=cfg.tuning.zeta_z, a_over_theta2=cand.a_over_theta2,
                      inv_t_theta2=-float(plant.a[1, 1]))
    st = _settings(cfg, cand.speed_max_mps)
    model = synthesis_model(plant, zs, st)
    w = Weights.bryson(st, cand.weight_scale)
    res = solve_gains(model, w)
    gp = generator_plant or plant
    n_a = n_alpha_g_per_rad(gp.a, gp.airspeed_mps)          # the flown aircraft's, for M(s) and CAP
    model_zeros = target_zeros(n_a, cap_target=cfg.tuning.cap_preferred, zeta=cfg.tuning.zeta_z,
                               a_over_theta2=1.0, inv_t_theta2=-float(gp.a[1, 1]))
    law = law_point(model, res.k, gp, command_model=model_zeros,
                    speed_term_g_per_mps=cfg.speed_term_g_per_mps,
                    delay_s=cfg.delay_s, actuator_bandwidth_rad_s=st.actuator_bandwidth_rad_s,
                    filter_pole_ratio=cfg.filter_pole_ratio,
                    generator_slow_zeta_min=cfg.generator_slow_zeta_min,
                    generator_slow_decay_min_per_s=cfg.generator_slow_decay_min_per_s)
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


def _analysis_plants(point: GridPoint, partner: GridPoint | None):
    """(trim, design plant, own design plant, analysis plants): with a ``partner``
    (``break_partners``) the design plant is the partner's and both analysis plants are kept."""
    tr, plant, plant_an = plant_at(point)
    if partner is None:
        return tr, plant, plant, [plant_an]
    _, p_plant, p_an = plant_at(partner)
    return tr, p_plant, plant, [plant_an, p_an]


def evaluate_candidates(point: GridPoint, cfg: DesignConfig, partner: GridPoint | None = None
                        ) -> list[CandidateResult]:
    """Quick analysis (no disk margin, no step) of every tuning candidate at ``point``; with a
    ``partner`` each candidate is designed on the partner's plant and must hold on both."""
    tr, plant, own, plants_an = _analysis_plants(point, partner)
    req, tun = cfg.requirements, cfg.tuning
    results: list[CandidateResult] = []
    for cand in candidates(cfg):
        try:
            *_, law, an = design_candidate(plant, cfg, cand, full=False, analysis_plant=plants_an[0],
                                           generator_plant=own)
            others = [analyse(p, linear_controller(law), cfg.analysis,
                              n_alpha=n_alpha_g_per_rad(p.a, p.airspeed_mps),
                              speed_term_g_per_mps=cfg.speed_term_g_per_mps, full=False)
                      for p in plants_an[1:]]
        except (ValueError, np.linalg.LinAlgError) as e:   # e.g. an ill-conditioned Riccati problem
            results.append(CandidateResult(cand, False, math.inf, math.nan, math.nan, -math.inf, -math.inf,
                                           f"{type(e).__name__}: {e}"))
            continue
        feasible, shortfall = True, 0.0
        for a in [an, *others]:
            buffered = check_point(a, req, buffer_gm_db=tun.buffer_gain_margin_db,
                                   buffer_pm_deg=tun.buffer_phase_margin_deg, buffer_zeta=tun.buffer_zeta,
                                   buffer_cap_ratio=tun.buffer_cap_ratio, include_disk=False)
            feasible &= all(c.passed for c in buffered)
            shortfall += total_shortfall(check_point(a, req, include_disk=False))
        gm, pm = _worst(an)
        results.append(CandidateResult(cand, feasible, shortfall, an.cap, an.short_period.zeta, gm, pm))
    return results


def break_partners(trimmed: list, skipped: list, grid, tuning) -> dict[GridPoint, GridPoint]:
    """Nodes next to an alpha break of the aero tables (``tuning.alpha_breaks_deg``) on its more
    stable side, and the partner each is designed on.

    TP-1538's tables are linear between 5-deg alpha breakpoints, so the derivatives jump at a
    breakpoint. At 10 deg the airframe goes from statically stable to divergent (10 668 m, xcg
    0.35, W 1.2: M_alpha -0.13 1/s^2 at 9.7 deg, +1.60 at 10.05 deg; divergence +0.92 1/s), at
    15 deg back (+0.37 at 14.9 deg, -0.68 at 15.7 deg). A cell with corners on both sides of a
    break flies, on its less stable side, gains partly designed for the stable airframe. So a node
    within ``alpha_break_window_deg`` of a break, with an altitude or Mach neighbour (index +-1)
    on the other side of it (or not designed: beyond the grid's alpha limit or untrimmable), is
    designed on its *partner* -- the same altitude, xcg and weight at the Mach whose 1-g trim
    alpha is ``alpha_break_partner_deg`` across the break -- when the partner's airframe is the
    less stable (larger M_alpha); its candidate must then hold on both plants. Returns {node:
    partner}."""
    import itertools

    import scipy.optimize

    if not tuning.alpha_breaks_deg:
        return {}
    alpha = {t.point: math.degrees(t.trim.alpha_rad) for t in trimmed}
    axes = (grid.altitude_m, grid.mach, grid.xcg, grid.weight_factor)

    def key(p):
        return (axes[0].index(p.altitude_m), axes[1].index(p.mach), axes[2].index(p.xcg),
                axes[3].index(p.weight_factor))

    by_key = {key(t.point): t.point for t in trimmed} | {key(s.point): s.point for s in skipped}
    neighbours = [(i, j, 0, 0) for i, j in itertools.product((-1, 0, 1), repeat=2)]
    out = {}
    for pt, a in alpha.items():
        k = key(pt)
        others = [by_key.get(tuple(i + j for i, j in zip(k, d))) for d in neighbours]
        others = [alpha.get(q, math.inf) for q in others if q is not None]   # not designed: beyond
        for brk in tuning.alpha_breaks_deg:
            side = 1.0 if a >= brk else -1.0
            across = any((b >= brk) != (side > 0) for b in others)
            if abs(a - brk) > tuning.alpha_break_window_deg or not across:
                continue
            goal = brk - side * tuning.alpha_break_partner_deg

            def f(m, pt=pt, goal=goal):
                params = nominal().with_weight_factor(pt.weight_factor).with_xcg(pt.xcg)
                p = GridPoint(pt.altitude_m, float(m), pt.xcg, pt.weight_factor)
                tr = trim(params, altitude_m=p.altitude_m, airspeed_mps=p.airspeed_mps)
                return math.degrees(tr.alpha_rad) - goal

            step = 0.01 * side                 # Mach up lowers the 1-g trim alpha
            m0, m1 = pt.mach, pt.mach
            try:
                while side * f(m1) > 0.0 and abs(m1 - pt.mach) < 0.5 * pt.mach:
                    m0, m1 = m1, min(m1 + step, axes[1][-1])
                    if m1 == m0:
                        raise ValueError("at the grid's Mach limit")
                m = scipy.optimize.brentq(f, min(m0, m1), max(m0, m1), xtol=1e-5)
            except ValueError:        # no trim there (TrimError), no sign change: the node's own plant
                continue
            partner = GridPoint(pt.altitude_m, float(m), pt.xcg, pt.weight_factor)
            if plant_at(partner)[1].a[2, 1] > plant_at(pt)[1].a[2, 1]:
                out[pt] = partner
                break
    return out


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
                 preferred: Candidate | None = None, partner: GridPoint | None = None) -> PointDesign:
    """Trim, linearise and tune the design at ``point`` (module docstring); ``preferred`` is
    taken if it is feasible here (``common_candidate``); with a ``partner`` (``break_partners``)
    the law is designed on the partner's plant and analysed on the node's own."""
    tr, plant, own, plants_an = _analysis_plants(point, partner)
    plant_an = plants_an[0]
    req, tun = cfg.requirements, cfg.tuning
    if results is None:
        results = evaluate_candidates(point, cfg, partner)

    def pref(r: CandidateResult) -> tuple[float, float]:
        return preference(r, tun.cap_preferred)

    feasible = sorted((r for r in results if r.feasible), key=pref)
    feasible.sort(key=lambda r: r.candidate != preferred)          # stable: preferred first
    ranked = feasible + sorted((r for r in results if not r.feasible and math.isfinite(r.shortfall)),
                               key=lambda r: (r.shortfall, pref(r)))
    if not ranked:
        errors = sorted({r.error for r in results if r.error})
        raise ValueError(f"no tuning candidate could be designed ({len(results)} tried): "
                         + "; ".join(errors[:2]) + (f"; and {len(errors) - 2} other errors" if len(errors) > 2
                                                    else ""))
    best = None
    for r in ranked:                               # full analysis; the disk margin decides last
        zs, w, law, an = design_candidate(plant, cfg, r.candidate, full=True, analysis_plant=plant_an,
                                          generator_plant=own)
        checks = check_point(an, req)
        best = best or (r, zs, w, law, an, checks)
        if all(c.passed for c in checks) or not r.feasible:
            best = (r, zs, w, law, an, checks)
            break
    r, zs, w, law, an, checks = best
    p_s = float(isa1976(point.altitude_m)[1])
    return PointDesign(point, tr.qbar_pa, tr.mach, p_s, tr.alpha_rad, tr.elevator_rad, tr.throttle, tr.nz_g,
                       n_alpha_g_per_rad(own.a, own.airspeed_mps),      # the node's own aircraft
                       -float(own.a[1, 1]), r.candidate, zs, w, law, an, checks, results, partner)


def evaluate_safe(args: tuple) -> list[CandidateResult] | str:
    """``evaluate_candidates`` for a process pool (point, cfg, partner): a failure comes back as
    its reason."""
    point, cfg, partner = args
    try:
        return evaluate_candidates(point, cfg, partner)
    except (ValueError, np.linalg.LinAlgError) as e:   # TrimError, EnvelopeError
        return f"{type(e).__name__}: {e}"


def design_point_safe(args) -> PointDesign | tuple[GridPoint, str]:
    """``design_point`` for a process pool: a failure comes back as (point, reason)."""
    point, cfg, results, preferred, partner = args
    try:
        return design_point(point, cfg, results=results, preferred=preferred, partner=partner)
    except (ValueError, np.linalg.LinAlgError) as e:
        return point, f"{type(e).__name__}: {e}"
