"""The linear criteria of the flown schedule on a dispersed aircraft (issue 14, item 2: the
campaigns' linear criteria): at one flight condition and one model dispersion
(``f16_plant.uncertainty``), trim and linearise the *dispersed* aircraft, fly the schedule's
interpolated law there (the law does not know the dispersion: it keeps its nominal internal
actuator and delay models), and check every requirement of the clearance on the analysis model
with the dispersed elevator actuator bandwidth and the extra loop delay.

Each requirement group of ``f16_design.requirements.GROUPS`` becomes one criterion, the
group's worst deficit: minus the smallest signed distance to its limit, in the group's unit
(<= 0 met; e.g. +1.2 for a gain margin 1.2 dB short of 6 dB, -3.0 with 3 dB in hand)."""

from __future__ import annotations

import dataclasses
import functools
import math

from f16_design.requirements import GROUPS

LINEAR_CRITERIA: dict[str, tuple[str, str]] = {   # criterion -> (unit, what)
    "lin_stability": ("1/s", GROUPS["stability"]),
    "lin_gain_margin": ("dB", GROUPS["gain_margin"]),
    "lin_phase_margin": ("deg", GROUPS["phase_margin"]),
    "lin_disk_gain_margin": ("dB", GROUPS["disk_gain_margin"]),
    "lin_zeta_sp": ("1", GROUPS["zeta_sp"]),
    "lin_cap": ("1/(g s^2)", GROUPS["cap"]),
    "lin_slow_zeta": ("1", GROUPS["slow_zeta"]),
}


@functools.cache
def _setup(schedule_path: str | None):
    from f16_fcs.schedule import DEFAULT_SCHEDULE, load_schedule

    from f16_design.config import load_design_config
    from f16_plant import nominal

    cfg = load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    return load_schedule(schedule_path or DEFAULT_SCHEDULE), cfg


def linear_criteria(altitude_m: float, mach: float, xcg: float, weight_factor: float,
                    dispersion: dict[str, float], schedule_path: str | None = None) -> dict[str, float]:
    """The criteria of ``LINEAR_CRITERIA`` at one point; ValueError (TrimError) when the
    dispersed aircraft does not trim there."""
    from f16_plant.atmosphere import isa1976

    from f16_design.clearance import analyse_flown
    from f16_design.grid import GridPoint
    from f16_design.synthesis import PlantModel
    from f16_plant import linearize, nominal, trim, uncertainty

    gs, cfg = _setup(schedule_path)
    d = uncertainty.check_dispersion(dispersion)
    params = uncertainty.apply(nominal().with_weight_factor(weight_factor).with_xcg(xcg), d)
    pt = GridPoint(altitude_m, mach, xcg, weight_factor)
    tr = trim(params, altitude_m=altitude_m, airspeed_mps=mach * float(isa1976(altitude_m)[3]))
    full = PlantModel.from_long(linearize(tr, params).longitudinal(include_lef=True), tr.airspeed_mps)
    an = dataclasses.replace(cfg.analysis, actuator_bandwidth_rad_s=params.elevator.bandwidth_rad_s,
                             delay_s=cfg.analysis.delay_s + uncertainty.extra_delay_s(d))
    fp = analyse_flown(gs, dataclasses.replace(cfg, analysis=an), pt, (tr, full.residualised(), full))
    out = {}
    for name in LINEAR_CRITERIA:
        group = name.removeprefix("lin_")
        ex = [r.excess for r in fp.requirements if r.group == group]
        out[name] = -min(ex) if ex else math.nan
    return out
