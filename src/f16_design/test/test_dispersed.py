"""Linear criteria of the flown schedule on a dispersed aircraft (issue 14: the campaigns'
linear criteria): the nominal dispersion is the clearance's analysis, and a dispersion moves the
criteria the way the physics says."""

import math
import re

import pytest
from f16_design.dispersed import LINEAR_CRITERIA, _setup, linear_criteria

POINT = (4572.0, 0.46, 0.30, 1.0)       # 15 000 ft, Mach 0.46, xcg 0.30, nominal weight


def _worst_phase(requirements):
    pm = [r for r in requirements if r.group == "phase_margin"]
    return min(pm, key=lambda r: r.excess)


def test_the_nominal_dispersion_is_the_clearance_analysis():
    from f16_design.clearance import analyse_flown
    from f16_design.grid import GridPoint

    gs, cfg = _setup(None)
    fp = analyse_flown(gs, cfg, GridPoint(*POINT))
    lin = linear_criteria(*POINT, {})
    assert set(lin) == set(LINEAR_CRITERIA)
    for name, v in lin.items():
        ex = [r.excess for r in fp.requirements if r.group == name.removeprefix("lin_")]
        assert v == pytest.approx(-min(ex), rel=1e-12, abs=1e-12), name
    assert all(v <= 0 for v in lin.values())            # the point is cleared


def test_extra_loop_delay_costs_phase_margin_omega_times_the_delay():
    """An exact extra delay leaves every loop's gain alone, so the worst crossing stays where it
    is and loses w_c x delay of phase: 20 ms at the worst break's crossover, within 2 %."""
    from f16_design.clearance import analyse_flown
    from f16_design.grid import GridPoint

    gs, cfg = _setup(None)
    worst = _worst_phase(analyse_flown(gs, cfg, GridPoint(*POINT)).requirements)
    w_c = float(re.search(r"([\d.]+(?:e-?\d+)?) rad/s", worst.check.name).group(1))
    lost = linear_criteria(*POINT, {"delay_s": 0.02})["lin_phase_margin"] - linear_criteria(*POINT, {})[
        "lin_phase_margin"]
    assert lost == pytest.approx(math.degrees(w_c * 0.02), rel=0.02)


def test_a_slower_elevator_and_a_forward_neutral_point_cost_margin():
    nom = linear_criteria(*POINT, {})
    slow = linear_criteria(*POINT, {"elevator_bandwidth": 0.5})
    assert slow["lin_phase_margin"] > nom["lin_phase_margin"] + 1.0        # at least 1 deg less margin
    assert slow["lin_disk_gain_margin"] > nom["lin_disk_gain_margin"] + 0.5
    # the neutral point 0.03 c-bar forward: less static stability, a lower closed-loop short
    # period, so its CAP comes nearer the 0.28 floor (and 0.03 aft moves it away)
    fwd = linear_criteria(*POINT, {"cm_ref_shift_mac": -0.03})
    aft = linear_criteria(*POINT, {"cm_ref_shift_mac": 0.03})
    assert fwd["lin_cap"] > nom["lin_cap"] > aft["lin_cap"]
