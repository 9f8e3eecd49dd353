"""Assemble the gain schedule from the point designs, and check it at the cell centres.

Grid nodes that were not designed (no 1-g trim inside the alpha limit, or a design error) are
filled with the nearest designed node along Mach at the same altitude, xcg and weight (else
along altitude); they are marked ``filled`` in the file and in the report. The cell-centre
check trims and linearises the aircraft at the centre of every cell whose corners were all
designed, flies the *interpolated* law there in the analysis model, and checks every
requirement again.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize
from f16_fcs.schedule import CONSTANTS, POINT_FIELDS, GainSchedule
from f16_plant.atmosphere import isa1976

from f16_design.analysis import PointAnalysis, analyse
from f16_design.config import DesignConfig
from f16_design.controller import LawPoint, linear_controller
from f16_design.design import PointDesign, plant_at
from f16_design.grid import DesignGrid, GridPoint
from f16_design.handling import n_alpha_g_per_rad
from f16_design.requirements import Check, check_point
from f16_plant import nominal

_LAW_FIELDS = [f.name for f in dataclasses.fields(LawPoint)]


def _index(grid: DesignGrid, pt: GridPoint) -> tuple[int, int, int, int]:
    """Index in schedule order: static pressure ascending = altitude descending."""
    ih = grid.altitude_m.index(pt.altitude_m)
    return (len(grid.altitude_m) - 1 - ih, grid.mach.index(pt.mach), grid.xcg.index(pt.xcg),
            grid.weight_factor.index(pt.weight_factor))


def point_fields(d: PointDesign) -> dict[str, np.ndarray]:
    law = d.law
    out = {n: np.asarray(getattr(law, n), dtype=float) for n in POINT_FIELDS if n in _LAW_FIELDS}
    out.update(alpha_trim_rad=np.asarray(d.alpha_trim_rad), elevator_trim_rad=np.asarray(d.elevator_trim_rad),
               throttle_trim=np.asarray(d.throttle_trim), qbar_pa=np.asarray(d.qbar_pa),
               nz_trim_g=np.asarray(d.nz_trim_g))
    return out


def _record(d: PointDesign) -> dict:
    an = d.analysis
    m = {k: {"gain_increase_db": _f(v.gain_increase_db), "gain_reduction_db": _f(v.gain_reduction_db),
             "phase_margin_deg": _f(v.phase_margin_deg), "crossover_rad_s": _f(v.crossover_rad_s),
             "delay_margin_s": _f(v.delay_margin_s)}
         for k, v in an.margins.items()}
    return {
        "status": "designed", "passed": d.passed,
        "targets": {"omega_z_rad_s": _f(d.zeros.omega_rad_s), "zeta_z": _f(d.zeros.zeta),
                    "a_z_rad_s": _f(d.zeros.a_rad_s), "cap_target": _f(d.candidate.cap_target),
                    "weight_scale": _f(d.candidate.weight_scale),
                    "speed_max_mps": _f(d.candidate.speed_max_mps)},
        "achieved": {"margins": m, "disk_gain_margin_db": _f(an.disk_gain_margin_db),
                     "disk_phase_margin_deg": _f(an.disk_phase_margin_deg),
                     "omega_sp_rad_s": _f(an.short_period.wn_rad_s), "zeta_sp": _f(an.short_period.zeta),
                     "cap": _f(an.cap), "rise_time_s": _f(an.step.rise_time_s),
                     "overshoot_pct": _f(an.step.overshoot_pct), "error_at_5s_g": _f(an.step.error_at_5s_g)},
        "failures": [str(c) for c in d.failures],
    } | ({} if d.designed_on is None else {"designed_on": {"altitude_m": d.designed_on.altitude_m,
                                                           "mach": round(d.designed_on.mach, 6),
                                                           "why": "alpha break partner"}})


def _f(x: float) -> float | str:
    x = float(x)
    return round(x, 6) if math.isfinite(x) else ("inf" if x > 0 else "-inf" if x < 0 else "nan")


class ScheduleBuildError(ValueError):
    """The designs do not make a schedule (nothing designed, or a node with no designed node on its
    Mach or altitude line to fill it from); the message names the node."""


def build_schedule(grid: DesignGrid, designs: list[PointDesign], cfg: DesignConfig,
                   metadata: dict) -> GainSchedule:
    """The schedule on the grid's nodes; ``ScheduleBuildError`` if the designs cannot fill it."""
    if not designs:
        raise ScheduleBuildError("no grid point was designed: nothing to schedule")
    shape = (len(grid.altitude_m), len(grid.mach), len(grid.xcg), len(grid.weight_factor))
    by_index = {_index(grid, d.point): d for d in designs}
    first = point_fields(designs[0])
    fields = {n: np.full(shape + first[n].shape, np.nan) for n in POINT_FIELDS}
    for d in designs:
        f = point_fields(d)
        for n in POINT_FIELDS:
            if f[n].shape != first[n].shape:
                raise ValueError(f"field {n!r} has shape {f[n].shape} at {d.point}, {first[n].shape} "
                                 "elsewhere: the law's structure must be the same at every point")
            fields[n][_index(grid, d.point)] = f[n]
    records = []
    for idx in np.ndindex(*shape):
        ip, im, ix, iw = idx
        h = grid.altitude_m[shape[0] - 1 - ip]
        pt = GridPoint(h, grid.mach[im], grid.xcg[ix], grid.weight_factor[iw])
        base = {"index": list(idx), "altitude_m": pt.altitude_m, "mach": pt.mach, "xcg": pt.xcg,
                "weight_factor": pt.weight_factor}
        if idx in by_index:
            records.append(base | _record(by_index[idx]))
            continue
        src = _nearest(idx, by_index, shape)
        if src is None:
            raise ScheduleBuildError(f"grid node {pt} has no designed node on its Mach or altitude line "
                                     "to fill it from")
        for n in POINT_FIELDS:
            fields[n][idx] = fields[n][src]
        records.append(base | {"status": "filled", "filled_from": list(src), "passed": None})
    el = nominal().elevator                       # the actuator limits of f16_plant's aircraft data
    consts = {"speed_term_g_per_mps": cfg.speed_term_g_per_mps, "delay_s": cfg.delay_s,
              "actuator_bandwidth_rad_s": cfg.analysis.actuator_bandwidth_rad_s,
              "elevator_min_rad": el.min_rad, "elevator_max_rad": el.max_rad,
              "elevator_rate_rad_s": el.rate_rad_s, "stick_force_per_g_n": cfg.analysis.stick_force_per_g_n}
    assert set(consts) == set(CONSTANTS)
    bps = {"static_pressure_pa": np.array([float(isa1976(h)[1]) for h in reversed(grid.altitude_m)]),
           "mach": np.array(grid.mach), "xcg": np.array(grid.xcg),
           "weight_factor": np.array(grid.weight_factor)}
    gs = GainSchedule(bps, fields, consts, records, metadata)
    gs.validate()
    return gs


def _nearest(idx, designed: dict, shape) -> tuple[int, ...] | None:
    ip, im, ix, iw = idx
    for axis in (1, 0):
        n = shape[axis]
        for dist in range(1, n):
            for sign in (1, -1):
                j = list(idx)
                j[axis] += sign * dist
                if 0 <= j[axis] < n and tuple(j) in designed:
                    return tuple(j)
    return None


def altitude_from_static_pressure(p_pa: float) -> float:
    """ISA altitude (m) of a static pressure, by root finding on ``isa1976``."""
    return scipy.optimize.brentq(lambda h: float(isa1976(h)[1]) - p_pa, -500.0, 20000.0, xtol=1e-6)


@dataclass(frozen=True)
class CellCheck:
    """Requirements at one cell centre with interpolated gains; ``outside`` if the centre is not
    a 1-g trim point inside the alpha limit (then nothing is checked there)."""

    point: GridPoint
    static_pressure_pa: float
    corners_designed: int
    analysis: PointAnalysis | None
    checks: list[Check]
    outside: str = ""

    @property
    def passed(self) -> bool:
        return not self.outside and all(c.passed for c in self.checks)


def cell_centre_checks(gs: GainSchedule, cfg: DesignConfig, *, trim_alpha_max_deg: float) -> list[CellCheck]:
    """Requirements at the centre of every cell (corners designed or filled) that trims, with
    the interpolated gains: what the control law flies between the design points."""
    designed = {tuple(p["index"]) for p in gs.points if p["status"] == "designed"}
    shape = gs.grid_shape
    names = list(gs.breakpoints)
    out = []
    for lo in np.ndindex(*[max(n - 1, 1) for n in shape]):
        corners = {tuple(lo[i] + (c >> i & 1 if shape[i] > 1 else 0) for i in range(4)) for c in range(16)}
        hi = [min(lo[i] + 1, shape[i] - 1) for i in range(4)]
        centre = [0.5 * (gs.breakpoints[names[i]][lo[i]] + gs.breakpoints[names[i]][hi[i]]) for i in range(4)]
        p_s, mach, xcg, wf = centre
        pt = GridPoint(altitude_from_static_pressure(p_s), mach, xcg, wf)
        n_des = len(corners & designed)
        try:
            tr, plant, plant_an = plant_at(pt)
        except ValueError as e:
            out.append(CellCheck(pt, p_s, n_des, None, [], f"no 1-g trim ({e})"))
            continue
        if math.degrees(tr.alpha_rad) > trim_alpha_max_deg:
            out.append(CellCheck(pt, p_s, n_des, None, [],
                                 f"trim alpha {math.degrees(tr.alpha_rad):.1f} deg above the grid limit"))
            continue
        law = LawPoint.from_schedule(gs.at(*centre), gs.constants)
        an = analyse(plant_an, linear_controller(law), cfg.analysis,
                     n_alpha=n_alpha_g_per_rad(plant.a, plant.airspeed_mps),
                     speed_term_g_per_mps=cfg.speed_term_g_per_mps)
        out.append(CellCheck(pt, p_s, n_des, an, check_point(an, cfg.requirements)))
    return out
