"""Clearance of the flown schedule between the design nodes (issue 11; design-reference.md sec. 5b).

Seeded random flight conditions are drawn in the clearance box of ``design.yaml`` (altitude,
Mach, xcg, weight factor). A draw is *inside the envelope* when the aircraft trims in 1-g level
flight with alpha at or below ``trim_alpha_max_deg`` (the design grid's limit); draws outside are
counted and reported with the reason, never analysed. At every inside point the law is the
schedule's **interpolated** law at the measured (static pressure, Mach) and the point's xcg and
weight, exactly what ``f16_fcs`` flies, analysed on the analysis model (actuator, sensors, exact
80 ms for classical margins, Pade for eigenvalues and disk margins) of ``f16_design.analysis``.

Requirements at every point (``clearance_checks``):
- closed loop stable with margin: every eigenvalue real part <= ``stability_real_max_1_s``;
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

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from f16_plant.atmosphere import isa1976

from f16_design.analysis import LOW_BAND_RAD_S, PointAnalysis, analyse
from f16_design.config import ClearanceSettings, DesignConfig
from f16_design.controller import LawPoint, linear_controller
from f16_design.grid import GridPoint
from f16_design.handling import cap, n_alpha_g_per_rad
from f16_design.requirements import Check

# MIL-F-9490D Table III below 0.06 Hz (design-reference.md sec. 3.3)
LOW_BAND_GAIN_MARGIN_DB = 4.5
LOW_BAND_PHASE_MARGIN_DEG = 30.0

GROUPS: dict[str, str] = {
    "stability": "closed-loop stability (largest eigenvalue real part)",
    "gain_margin": "classical gain margin, both ways, actuator + every sensor break",
    "phase_margin": "classical phase margin, actuator + every sensor break",
    "disk_gain_margin": "disk gain margin at the actuator input",
    "zeta_sp": "closed-loop short-period damping",
    "cap": "closed-loop short-period CAP",
    "zeta_cmd": "commanded-response (command model) damping",
    "cap_cmd": "commanded-response (command model) CAP",
    "slow_zeta": "slow oscillatory modes damping",
}


@dataclass(frozen=True)
class Requirement:
    """One checked requirement at a point: its group (``GROUPS``), where it was evaluated (loop
    and band, or mode) and the check."""

    group: str
    where: str
    check: Check

    @property
    def excess(self) -> float:
        """Signed distance to the limit in the check's unit, >= 0 when met."""
        c = self.check
        if not math.isfinite(c.value):
            return math.inf if (c.value > 0) == (c.sense == ">=") else -math.inf
        return c.value - c.limit if c.sense == ">=" else c.limit - c.value


def _band(freq: float) -> tuple[str, float, float]:
    if math.isfinite(freq) and freq < LOW_BAND_RAD_S:
        return "below 0.06 Hz", LOW_BAND_GAIN_MARGIN_DB, LOW_BAND_PHASE_MARGIN_DEG
    return "0.06 Hz and above", math.nan, math.nan


def clearance_checks(an: PointAnalysis, law: LawPoint, cfg: DesignConfig, *, n_alpha: float,
                     stability_real_max_1_s: float) -> list[Requirement]:
    """Every clearance requirement of the module docstring at one analysed point."""
    req = cfg.requirements
    out = [Requirement("stability", "all closed-loop eigenvalues",
                       Check("largest eigenvalue real part", float(max(an.closed_loop_eigenvalues.real)),
                             stability_real_max_1_s, "<=", "1/s"))]
    for loop, m in an.margins.items():
        where = "actuator input" if loop == "actuator" else f"{loop} sensor"
        worst: dict[str, Requirement] = {}
        for kind, value, freq in m.crossings:
            band, gm_lo, pm_lo = _band(freq)
            group = "phase_margin" if kind == "phase" else "gain_margin"
            if kind == "phase":
                limit, unit = (pm_lo if math.isfinite(pm_lo) else req.phase_margin_deg), "deg"
            else:
                limit, unit = (gm_lo if math.isfinite(gm_lo) else req.gain_margin_db), "dB"
            r = Requirement(group, f"{where}, {kind.replace('_', ' ')} at {freq:.3g} rad/s ({band})",
                            Check(f"{kind.replace('_', ' ')} margin", value, limit, ">=", unit))
            if group not in worst or r.excess < worst[group].excess:
                worst[group] = r
        out += list(worst.values())
    out.append(Requirement("disk_gain_margin", "actuator input",
                           Check("disk gain margin", an.disk_gain_margin_db, req.disk_gain_margin_db, ">=",
                                 "dB")))
    sp = an.short_period
    zlo, zhi = req.zeta_sp
    clo, chi = req.cap
    sp_where = f"closed-loop pair {sp.wn_rad_s:.3g} rad/s"
    out += [Requirement("zeta_sp", sp_where, Check("zeta_sp (min)", sp.zeta, zlo, ">=", "")),
            Requirement("zeta_sp", sp_where, Check("zeta_sp (max)", sp.zeta, zhi, "<=", "")),
            Requirement("cap", sp_where, Check("CAP (min)", an.cap, clo, ">=", "1/(g s^2)")),
            Requirement("cap", sp_where, Check("CAP (max)", an.cap, chi, "<=", "1/(g s^2)"))]
    cap_cmd = cap(law.model_omega_rad_s, n_alpha)
    cm_where = f"command model {law.model_omega_rad_s:.3g} rad/s"
    zm, cu = law.model_zeta, "1/(g s^2)"
    out += [Requirement("zeta_cmd", cm_where, Check("command model zeta (min)", zm, zlo, ">=", "")),
            Requirement("zeta_cmd", cm_where, Check("command model zeta (max)", zm, zhi, "<=", "")),
            Requirement("cap_cmd", cm_where, Check("command model CAP (min)", cap_cmd, clo, ">=", cu)),
            Requirement("cap_cmd", cm_where, Check("command model CAP (max)", cap_cmd, chi, "<=", cu))]
    for mode in an.slow_modes:
        lam = mode.eigenvalues[0]
        if abs(lam.imag) > 1e-9:
            out.append(Requirement("slow_zeta", f"slow mode {abs(lam):.3g} rad/s",
                                   Check("slow mode zeta", mode.zeta, req.phugoid_zeta_min, ">=", "")))
    return [r if not math.isnan(r.check.value) else
            Requirement(r.group, r.where + " (not found)",
                        Check(r.check.name, -math.inf, r.check.limit, r.check.sense, r.check.unit))
            for r in out]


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

    @property
    def passed(self) -> bool:
        return not self.outside and all(r.check.passed for r in self.requirements)

    def worst(self, group: str) -> Requirement | None:
        rs = [r for r in self.requirements if r.group == group]
        return min(rs, key=lambda r: r.excess / max(abs(r.check.limit), 1e-3), default=None)


def evaluate_point(args: tuple) -> ClearancePoint:
    """Trim at the drawn point and, inside the envelope, analyse the interpolated law there."""
    from f16_fcs.schedule import load_schedule

    from f16_design.design import plant_at

    index, pt, schedule_path, cfg, st = args
    gs = _schedule_cache.get(schedule_path) or _schedule_cache.setdefault(schedule_path,
                                                                          load_schedule(schedule_path))
    try:
        tr, plant, plant_an = plant_at(pt)
    except ValueError as e:                               # TrimError, EnvelopeError
        return ClearancePoint(index, pt, f"no 1-g trim: {str(e).splitlines()[0]}")
    alpha_deg = math.degrees(tr.alpha_rad)
    if alpha_deg > st.trim_alpha_max_deg:
        return ClearancePoint(index, pt, f"1-g trim alpha {alpha_deg:.1f} deg above "
                                         f"{st.trim_alpha_max_deg:g} deg", alpha_deg, tr.qbar_pa)
    p_s = float(isa1976(pt.altitude_m)[1])
    law = LawPoint.from_schedule(gs.at(p_s, pt.mach, pt.xcg, pt.weight_factor), gs.constants)
    n_a = n_alpha_g_per_rad(plant.a, plant.airspeed_mps)
    an = analyse(plant_an, linear_controller(law), cfg.analysis, n_alpha=n_a,
                 speed_term_g_per_mps=cfg.speed_term_g_per_mps)
    reqs = clearance_checks(an, law, cfg, n_alpha=n_a, stability_real_max_1_s=st.stability_real_max_1_s)
    return ClearancePoint(index, pt, "", alpha_deg, tr.qbar_pa, tuple(reqs),
                          tuple(gs.clamped(p_s, pt.mach, pt.xcg, pt.weight_factor)))


_schedule_cache: dict = {}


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
                out[g] = min(cands, key=lambda pr: pr[1].excess / max(abs(pr[1].check.limit), 1e-3))
        return out


def run_clearance(schedule_path: str | Path, cfg: DesignConfig, st: ClearanceSettings, *, jobs: int = 1,
                  progress: bool = True) -> ClearanceRun:
    """Draw and evaluate until ``st.points`` points inside the envelope are analysed (draws are
    taken in order, in batches, so the sample does not depend on ``jobs``)."""
    import contextlib
    import time

    from tqdm import tqdm

    from f16_design.run import _pool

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
