"""The command generator's slow pair, lag-shaped (issue 11, items 5 and 7; a design option,
``design.yaml`` ``generator_slow_decay_min_per_s``, measured and not shipped): its poles left of
the command-path requirement, the reference's static gain that of the target, and its error in
the first seconds far below the 0.02 g 5-s criterion."""

import dataclasses
import math

import numpy as np
import pytest
import scipy.signal as sg
from f16_design.controller import _open_loop_polys, command_generator, slow_lag

DECAY = 0.007          # 1/s: the setting measured (the clearance's command-path limit is 0.005)


@pytest.fixture(scope="module")
def slow_pair(ref_plant, cfg):
    """The slow complex pair of (Nz + c_V V) / elevator command at 15 000 ft / 500 ft/s
    (measured -0.0011 +- 0.0261j 1/s: zeta 0.04, nearly the neutral phugoid of an Nz law)."""
    _, nums = _open_loop_polys(ref_plant, cfg.speed_term_g_per_mps, cfg.analysis.actuator_bandwidth_rad_s)
    z = np.roots(np.trim_zeros(nums[4], "f"))
    return z[(np.abs(z) < 0.3) & (np.abs(z.imag) > 1e-12)]


def test_the_lag_places_the_slow_poles_and_keeps_the_static_gain(slow_pair, cfg):
    """R(s) = q (s + p) / (q (s + p) + d s): poles at or left of -decay (the setting
    measured, 0.007 1/s, against the clearance's -0.005), R(0) = 1; 1 - R after a step is 0.0069 at 5 s
    (limit 0.01, half the 0.02 g criterion; re-damping the pair to zeta 0.25 gives 0.052)."""
    decay = DECAY
    q = np.real(np.poly(slow_pair))
    p, d = slow_lag(q, decay, float(abs(slow_pair[0])))
    num, den = np.polymul(q, [1.0, p]), np.polymul(q, [1.0, p]) + np.array([0.0, 0.0, d, 0.0])
    assert np.roots(den).real.max() <= -decay * (1 - 1e-9)
    assert np.polyval(num, 0.0) / np.polyval(den, 0.0) == pytest.approx(1.0, abs=1e-12)
    t = np.linspace(0.0, 10.0, 1001)
    _, y = sg.step((num, den), T=t)
    assert 0.0 < 1.0 - y[500] <= 0.01
    w = abs(slow_pair[0])
    _, y_damped = sg.step((q, [1.0, 0.5 * w, w * w]), T=t)
    assert 1.0 - y_damped[500] > 4 * (1.0 - y[500])


def test_the_lag_generator_references_obey_the_plant_and_reach_the_target(ref_plant, cfg):
    """The generator with the lag: poles left of -decay; its reference states
    obey the plant's equations under the delayed, actuated u_ff; Nz_r + c_V V_r has the target's
    static gain (the integral has nothing to make up in the steady state)."""
    decay = DECAY
    num, den, _ = command_generator(ref_plant, omega=3.0, zeta=0.7,
                                    speed_term_g_per_mps=cfg.speed_term_g_per_mps, delay_s=cfg.delay_s,
                                    actuator_bandwidth_rad_s=cfg.analysis.actuator_bandwidth_rad_s,
                                    slow_zeta_min=cfg.generator_slow_zeta_min, slow_decay_min=decay)
    slow = np.roots(den)[np.abs(np.roots(den)) < 0.3]
    assert len(slow) == 3 and slow.real.max() <= -decay * (1 - 1e-6)
    s = 1j * np.concatenate([[1e-10], np.logspace(-2, 1.5, 40)])
    h = np.array([np.polyval(r, s) for r in num]) / np.polyval(den, s)
    wa, tau = cfg.analysis.actuator_bandwidth_rad_s, cfg.delay_s
    de = h[0] * (1 - s * tau / 2) / (1 + s * tau / 2) * wa / (s + wa)
    x = h[1:5]
    np.testing.assert_allclose(s * x, ref_plant.a @ x + np.outer(ref_plant.b[:, 0], de), rtol=1e-6, atol=1e-8)
    y_r = ref_plant.c_nz[0] @ x + ref_plant.d_nz * de + cfg.speed_term_g_per_mps * h[1]
    assert abs(y_r[0] / h[5][0] - 1.0) < 1e-6


UNPLACEABLE = 0.05     # 1/s: beyond the lag shaping at 15 000 ft / 500 ft/s (0.02 fails at 31 nodes)


def test_a_design_that_cannot_be_lag_shaped_says_so(ref_point, cfg):
    """Every candidate fails on the lag shaping: the design's error is that, not a generic one
    (it said "every Riccati problem failed" before 2026-12-23, with the slow_lag error swallowed)."""
    from f16_design.design import design_point

    bad = dataclasses.replace(cfg, generator_slow_decay_min_per_s=UNPLACEABLE)
    with pytest.raises(ValueError, match=r"no tuning candidate could be designed \(36 tried\): SlowLagError: "
                                         r"no lag shaping places the slow generator pair .* left of -0.05"):
        design_point(ref_point, bad)


def test_the_clearance_runs_on_when_its_own_generator_diagnostic_cannot_be_built(cfg):
    """The clearance's own-generator tracking column (a diagnostic, not a requirement) is NaN where
    the settings give no generator, the report says at how many points, and the requirements are
    still checked (it raised out of ``f16-clear`` before 2026-12-23)."""
    from f16_design.clearance import run_clearance
    from f16_design.clearance_report import tracking_lines

    from f16_fcs import DEFAULT_SCHEDULE

    bad = dataclasses.replace(cfg, generator_slow_decay_min_per_s=UNPLACEABLE)
    st = dataclasses.replace(cfg.clearance, points=2)
    run = run_clearance(DEFAULT_SCHEDULE, bad, st, jobs=1, progress=False)
    assert len(run.inside) == 2
    for p in run.inside:
        assert math.isnan(p.tracking.own_generator_5s_g) and math.isfinite(p.tracking.flown_5s_g)
        assert p.requirements and all(math.isfinite(r.check.value) for r in p.requirements)
    assert any("none computable (2 points)" in line for line in tracking_lines(run.inside))
