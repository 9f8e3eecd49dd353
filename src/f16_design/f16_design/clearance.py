"""Clearance of the flown schedule between the design nodes (issue 11; design-reference.md sec. 5b).

Seeded random flight conditions are drawn in the clearance box of ``design.yaml`` (altitude,
Mach, xcg, weight factor). A draw is *inside the envelope* when the aircraft trims in 1-g level
flight with alpha at or below ``trim_alpha_max_deg`` (the design grid's limit); draws outside are
counted and reported with the reason, never analysed. At every inside point the law is the
schedule's **interpolated** law at the measured (static pressure, Mach) and the point's xcg and
weight, exactly what ``f16_fcs`` flies, analysed on the analysis model (actuator, sensors, exact
80 ms for classical margins, Pade for eigenvalues and disk margins) of ``f16_design.analysis``.

Requirements at every point (``f16_design.requirements.requirement_checks``, the same list the
design nodes are tuned against):
- closed loop stable with margin: every eigenvalue real part <= ``stability_real_max_1_s``
  (requirements block);
- classical margins at the actuator input and every sensor break, both gain directions and phase,
  with MIL-F-9490D Table III by band: crossings below 0.06 Hz need 4.5 dB / 30 deg, crossings at
  or above it 6 dB / 45 deg (each crossing against its own band);
- disk gain margin at the actuator input >= 6 dB;
- the closed-loop short-period pair (what a gust or a model error sees) and the commanded
  response (the command model M(s) the law follows) both MIL-F-8785C Cat A Level 1:
  zeta 0.35..1.30, CAP 0.28..3.6 1/(g s^2);
- every slow oscillatory closed-loop mode zeta >= 0.04 (phugoid, Level 1).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from f16_fcs.schedule import GainSchedule
from f16_plant.atmosphere import isa1976

from f16_design.analysis import PointAnalysis, analyse, closed_loop, step_metrics
from f16_design.config import ClearanceSettings, DesignConfig
from f16_design.controller import LawPoint, linear_controller
from f16_design.grid import GridPoint
from f16_design.handling import n_alpha_g_per_rad
from f16_design.requirements import GROUPS, Requirement, requirement_checks


@dataclass(frozen=True)
class Tracking:
    """Nz - command (g per g of a command step) of the analysis model's step response at 3 and 5 s:
    the flown law, and the flown law with the command generator inverted from the point's own
    plant (``own_generator_step``): the part of the flown error that the interpolation of the
    generator between the nodes makes. Not a clearance requirement: the issue's 0.02 g 5 s after a
    0.5 g step is judged by the nonlinear sweep (``f16_sim.sweep``); it is 0.04 per g here."""

    flown_3s_g: float
    flown_5s_g: float
    own_generator_3s_g: float
    own_generator_5s_g: float


@dataclass(frozen=True)
class ClearancePoint:
    """One drawn flight condition: trim, and the requirements if inside the envelope."""

    index: int
    point: GridPoint
    outside: str                    # reason, "" when inside and analysed
    alpha_trim_deg: float = math.nan
    qbar_pa: float = math.nan
    requirements: tuple[Requirement, ...] = ()
    clamped: tuple[str, ...] = ()   # scheduling variables outside the schedule's grid
    corner_alpha_spread_deg: float = math.nan   # max - min 1-g trim alpha of the nodes it flies between
    height_mode: complex = complex(math.nan)     # 1/s, slowest feedback-loop root with the altitude state
    tracking: Tracking | None = None             # the linear 1-g step of the flown law (not a requirement)

    @property
    def passed(self) -> bool:
        return not self.outside and all(r.check.passed for r in self.requirements)

    def worst(self, group: str) -> Requirement | None:
        rs = [r for r in self.requirements if r.group == group]
        return min(rs, key=lambda r: r.normalised_excess, default=None)


@dataclass(frozen=True)
class FlownPoint:
    """The schedule's interpolated law at one trimmed flight condition and its analysis."""

    point: GridPoint
    alpha_trim_rad: float
    qbar_pa: float
    law: LawPoint
    analysis: PointAnalysis
    requirements: tuple[Requirement, ...]

    @property
    def passed(self) -> bool:
        return all(r.check.passed for r in self.requirements)


def analyse_flown(gs: GainSchedule, cfg: DesignConfig, pt: GridPoint, trimmed=None) -> FlownPoint:
    """Trim at ``pt`` (or take ``trimmed`` = ``plant_at(pt)``), interpolate the schedule there as
    the FCS does (measured static pressure and Mach, the point's xcg and weight) and analyse it."""
    from f16_design.design import plant_at

    tr, plant, plant_an = trimmed or plant_at(pt)
    p_s = float(isa1976(pt.altitude_m)[1])
    law = LawPoint.from_schedule(gs.at(p_s, tr.mach, pt.xcg, pt.weight_factor), gs.constants)
    n_a = n_alpha_g_per_rad(plant.a, plant.airspeed_mps)
    an = analyse(plant_an, linear_controller(law), cfg.analysis, n_alpha=n_a,
                 speed_term_g_per_mps=gs.constants["speed_term_g_per_mps"])
    reqs = tuple(requirement_checks(an, cfg.requirements, law=law, n_alpha=n_a))
    return FlownPoint(pt, tr.alpha_rad, tr.qbar_pa, law, an, reqs)


def evaluate_point(args: tuple) -> ClearancePoint:
    """Trim at the drawn point and, inside the envelope, analyse the interpolated law there."""
    from f16_design.design import plant_at

    index, pt, schedule_path, cfg, st = args
    gs = _schedule(schedule_path)
    try:
        tr, plant, plant_an = plant_at(pt)
    except ValueError as e:                               # TrimError, EnvelopeError
        return ClearancePoint(index, pt, f"no 1-g trim: {str(e).splitlines()[0]}")
    alpha_deg = math.degrees(tr.alpha_rad)
    if alpha_deg > st.trim_alpha_max_deg:
        return ClearancePoint(index, pt, f"1-g trim alpha {alpha_deg:.1f} deg above "
                                         f"{st.trim_alpha_max_deg:g} deg", alpha_deg, tr.qbar_pa)
    fp = analyse_flown(gs, cfg, pt, (tr, plant, plant_an))
    p_s = float(isa1976(pt.altitude_m)[1])
    return ClearancePoint(index, pt, "", alpha_deg, tr.qbar_pa, fp.requirements,
                          tuple(gs.clamped(p_s, tr.mach, pt.xcg, pt.weight_factor)),
                          corner_alpha_spread_deg(gs, p_s, tr.mach, pt.xcg, pt.weight_factor),
                          height_mode(gs, cfg, pt, tr, fp.law), tracking(fp, cfg, plant, plant_an))


def _errors_3_5_s(step) -> tuple[float, float]:
    return float(np.interp(3.0, step.t_s, step.nz_g) - 1.0), float(step.error_at_5s_g)


def own_generator_step(fp: FlownPoint, cfg: DesignConfig, plant, plant_an):
    """The analysis model's 1-g step of the flown law with its command generator replaced by the
    one the design would invert at this point (``controller.command_generator`` on the point's
    own plant, the flown command model and the design's generator settings)."""
    from f16_design.controller import command_generator

    law = fp.law
    num, den, _ = command_generator(plant, omega=law.model_omega_rad_s, zeta=law.model_zeta,
                                    speed_term_g_per_mps=law.speed_term_g_per_mps, delay_s=law.delay_s,
                                    actuator_bandwidth_rad_s=law.actuator_bandwidth_rad_s,
                                    slow_zeta_min=cfg.generator_slow_zeta_min,
                                    slow_decay_min=cfg.generator_slow_decay_min_per_s)
    own = dataclasses.replace(law, generator_num=num, generator_den=den)
    a, b_r, c_out, _, _ = closed_loop(plant_an, linear_controller(own), cfg.analysis)
    return step_metrics(a, b_r, c_out, cfg.analysis)


def tracking(fp: FlownPoint, cfg: DesignConfig, plant, plant_an) -> Tracking:
    """``Tracking`` at a flown point; the own-generator columns NaN where the design's generator
    settings give no generator on the point's own plant (a lag-shaped slow pair that cannot be
    placed, ``controller.slow_lag``): a diagnostic, so it does not stop the clearance."""
    from f16_design.controller import SlowLagError

    try:
        own = _errors_3_5_s(own_generator_step(fp, cfg, plant, plant_an))
    except SlowLagError:
        own = (math.nan, math.nan)
    return Tracking(*_errors_3_5_s(fp.analysis.step), *own)


def _trim_field_slope_per_m(gs: GainSchedule, pt: GridPoint, value) -> float:
    """d/dh (per m) of ``value(fields)`` of the schedule interpolated as the law takes its trims:
    at the measured static pressure and the Mach of the reference speed at the local speed of
    sound (``f16_fcs.longitudinal``, step 2); central difference over 10 m at the trim speed."""
    v = pt.airspeed_mps

    def at(alt: float) -> float:
        atm = isa1976(alt)
        return value(gs.at(float(atm[1]), v / float(atm[3]), pt.xcg, pt.weight_factor))
    return (at(pt.altitude_m + 5.0) - at(pt.altitude_m - 5.0)) / 10.0


def altitude_path_rad_per_m(gs: GainSchedule, pt: GridPoint, k_alpha: float) -> float:
    """d(elevator)/dh (rad/m) of the flown law's altitude path at a trim point: the elevator
    carries H(h) = K_alpha alpha_trim + elevator_trim of the trims interpolated with altitude."""
    return _trim_field_slope_per_m(
        gs, pt, lambda f: k_alpha * float(f["alpha_trim_rad"]) + float(f["elevator_trim_rad"]))


def nz_reference_path_g_per_m(gs: GainSchedule, pt: GridPoint) -> float:
    """d(nz_trim)/dh (g/m): the law measures Nz from the scheduled trim reading, which moves with
    altitude (gravity and the trim alpha), so its Nz input carries -this x dh."""
    return _trim_field_slope_per_m(gs, pt, lambda f: float(f["nz_trim_g"]))


def height_mode(gs: GainSchedule, cfg: DesignConfig, pt: GridPoint, tr, law: LawPoint) -> complex:
    """The slowest root (1/s) of the feedback loop with the altitude state added to the analysis
    plant (density and thrust change with height) and the law's altitude paths
    (``altitude_path_rad_per_m``, folded into the plant as an elevator input: it acts near
    1e-3 rad/s, far below the actuator and the delay; ``nz_reference_path_g_per_m`` into its
    Nz output). The analysis model of the design and of
    the requirements above has no altitude state: an Nz-command law without altitude feedback
    leaves the height neutral to first order, and this root is what the gradients with
    altitude make of it."""
    from f16_design.synthesis import PlantModel
    from f16_plant import linearize, nominal

    params = nominal().with_weight_factor(pt.weight_factor).with_xcg(pt.xcg)
    ls = linearize(tr, params).longitudinal(include_lef=True, include_altitude=True)
    io = list(ls.output_labels).index("nz_g")
    a, b = np.array(ls.A, dtype=float), np.asarray(ls.B, dtype=float)[:, :1]
    c, d = np.array(ls.C, dtype=float)[io:io + 1, :], float(np.asarray(ls.D)[io, 0])
    e_h = altitude_path_rad_per_m(gs, pt, float(law.k_plant[1]))
    a[:, -1] += b[:, 0] * e_h
    c[0, -1] += d * e_h - nz_reference_path_g_per_m(gs, pt)
    fb = linear_controller(law).feedback_part()
    lam = np.linalg.eigvals(closed_loop(PlantModel(a, b, c, d, tr.airspeed_mps), fb, cfg.analysis)[0])
    return complex(lam[np.argmax(lam.real)])


def corner_alpha_spread_deg(gs: GainSchedule, static_pressure_pa: float, mach: float, xcg: float,
                            weight_factor: float) -> float:
    """Spread (max - min, deg) of the 1-g trim alpha of the nodes the law interpolates between
    at a flight condition: how different the aircraft are whose designs are blended there."""
    a = [float(gs.fields["alpha_trim_rad"][k])
         for k, _ in gs.corners(static_pressure_pa, mach, xcg, weight_factor)]
    return math.degrees(max(a) - min(a))


@functools.lru_cache(maxsize=4)
def _schedule(path: str):
    """The schedule a worker process flies, loaded once per process."""
    from f16_fcs.schedule import load_schedule

    return load_schedule(path)


@dataclass
class ClearanceRun:
    settings: ClearanceSettings
    schedule_path: str
    points: list[ClearancePoint]       # inside and outside, in draw order
    wall_time_s: float

    @property
    def inside(self) -> list[ClearancePoint]:
        return [p for p in self.points if not p.outside]

    def worst_cases(self) -> dict[str, tuple[ClearancePoint, Requirement]]:
        """Per requirement group, the point and requirement with the smallest normalised excess."""
        out = {}
        for g in GROUPS:
            cands = [(p, p.worst(g)) for p in self.inside if p.worst(g) is not None]
            if cands:
                out[g] = min(cands, key=lambda pr: pr[1].normalised_excess)
        return out


def run_clearance(schedule_path: str | Path, cfg: DesignConfig, st: ClearanceSettings, *, jobs: int = 1,
                  progress: bool = True) -> ClearanceRun:
    """Draw and evaluate until ``st.points`` points inside the envelope are analysed (draws are
    taken in order, in batches, so the sample does not depend on ``jobs``)."""
    import contextlib
    import time

    from f16_plant.parallel import process_pool as _pool
    from tqdm import tqdm

    t0 = time.perf_counter()
    rng = np.random.default_rng(st.seed)
    points: list[ClearancePoint] = []
    n_in = 0
    bar = tqdm(total=st.points, desc="clearance", unit="pt", disable=not progress)
    with _pool(jobs) if jobs > 1 else contextlib.nullcontext() as ex:
        while n_in < st.points:
            need = st.points - n_in
            batch = st.draw(rng, max(8, int(math.ceil(need * 1.4))))
            work = [(len(points) + i, pt, str(schedule_path), cfg, st) for i, pt in enumerate(batch)]
            it = ex.map(evaluate_point, work, chunksize=2) if ex else map(evaluate_point, work)
            for p in it:
                if n_in >= st.points:
                    break
                points.append(p)
                if not p.outside:
                    n_in += 1
                    bar.update(1)
            if len(points) > 50 * st.points:
                raise ValueError("the clearance box is almost entirely outside the trimmable envelope")
    bar.close()
    return ClearanceRun(st, str(schedule_path), points, time.perf_counter() - t0)


def explain_point(gs: GainSchedule, cfg: DesignConfig, pt: GridPoint) -> list[str]:
    """Why the flown law passes or fails at ``pt`` (Markdown lines): the requirements the
    interpolated law misses there, the same aircraft flown with each corner node's gains alone
    (``GainSchedule.corners``; filled nodes marked), and a point design of its own with the
    shipped tuning (``f16_design.design.design_point``). Raises ValueError (TrimError,
    EnvelopeError) where the point does not trim."""
    from f16_design.design import design_point, plant_at

    tr, plant, plant_an = plant_at(pt)
    n_a = n_alpha_g_per_rad(plant.a, plant.airspeed_mps)
    c_v = gs.constants["speed_term_g_per_mps"]

    def missed(law: LawPoint, an: PointAnalysis | None = None) -> str:
        an = an or analyse(plant_an, linear_controller(law), cfg.analysis, n_alpha=n_a,
                           speed_term_g_per_mps=c_v)
        bad = sorted((r for r in requirement_checks(an, cfg.requirements, law=law, n_alpha=n_a)
                      if not r.check.passed), key=lambda r: r.normalised_excess)
        text = "; ".join(f"{r.check.name} {r.check.value:.3g} {r.check.unit}".strip() for r in bad[:3])
        more = f"; and {len(bad) - 3} more" if len(bad) > 3 else ""
        return f"{len(bad)}: {text}{more}" if bad else "-"

    p_s = float(isa1976(pt.altitude_m)[1])
    records = {tuple(r["index"]): r for r in gs.points}
    flown = analyse_flown(gs, cfg, pt, (tr, plant, plant_an)).law
    lines = [f"# Why the flown law passes or fails at {pt} (1-g trim alpha {math.degrees(tr.alpha_rad):.1f} "
             f"deg, qbar {tr.qbar_pa / 1000:.1f} kPa)", "",
             "| law flown on this aircraft | weight in the blend | node's 1-g trim alpha (deg) | "
             "requirements missed (worst first) |", "|---|---|---|---|",
             f"| the schedule, interpolated (what flies) | - | - | {missed(flown)} |"]
    for k, weight in gs.corners(p_s, tr.mach, pt.xcg, pt.weight_factor):
        node_law = LawPoint.from_schedule(gs.at(*(gs.breakpoints[n][i] for n, i in zip(gs.breakpoints, k))),
                                          gs.constants)              # at a node: the node's own numbers
        r = records.get(k, {})
        node = (f"h {r.get('altitude_m', math.nan):.0f} m, M {r.get('mach', math.nan):g}, xcg "
                f"{r.get('xcg', math.nan):g}, W {r.get('weight_factor', math.nan):g}; {r.get('status', '?')}")
        lines.append(f"| corner node ({node}) | {weight:.3f} | "
                     f"{math.degrees(float(gs.fields['alpha_trim_rad'][k])):.1f} | {missed(node_law)} |")
    pd = design_point(pt, cfg)
    c = pd.candidate
    lines.append(f"| a point design of its own (CAP target {c.cap_target:g}, a/theta2 {c.a_over_theta2:g}, "
                 f"weight scale {c.weight_scale:g}) | - | {math.degrees(tr.alpha_rad):.1f} | "
                 f"{missed(pd.law, pd.analysis)} |")
    return lines
