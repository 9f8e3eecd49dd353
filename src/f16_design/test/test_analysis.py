"""Margins against a hand-computed loop and python-control; the reference-point design."""

import math

import control as ct
import numpy as np
import pytest
import scipy.optimize
from f16_design.analysis import frequency_response, loop_margins, plant_side
from f16_design.controller import linear_controller, model_step_response

W = np.logspace(-3, 2.5, 1200)


def textbook(k, tau):
    """L(s) = K e^{-s tau} / (s (s + 1)) on the grid W."""
    s = 1j * W
    return k * np.exp(-s * tau) / (s * (s + 1))


@pytest.mark.parametrize(("k", "tau"), [(1.0, 0.1), (0.5, 0.3), (2.0, 0.08)])
def test_margins_of_a_delayed_integrator_lag_match_hand_values(k, tau):
    """Crossover: w sqrt(w^2 + 1) = K, so w_c^2 = (sqrt(1 + 4K^2) - 1)/2 and
    PM = 90 - atan(w_c) - w_c tau (deg). Phase crossover: atan(w) + w tau = 90 deg, and
    GM = w_p sqrt(w_p^2 + 1) / K."""
    wc = math.sqrt((math.sqrt(1 + 4 * k * k) - 1) / 2)
    pm = 90 - math.degrees(math.atan(wc)) - math.degrees(wc * tau)
    wp = scipy.optimize.brentq(lambda w: math.atan(w) + w * tau - math.pi / 2, 1e-3, 1e3)
    gm_db = 20 * math.log10(wp * math.sqrt(wp * wp + 1) / k)
    m = loop_margins(textbook(k, tau), W)
    assert m.crossover_rad_s == pytest.approx(wc, rel=1e-3)
    assert m.phase_margin_deg == pytest.approx(pm, abs=0.05)
    assert m.gain_increase_freq_rad_s == pytest.approx(wp, rel=1e-3)
    assert m.gain_increase_db == pytest.approx(gm_db, abs=0.02)
    assert m.gain_reduction_db == math.inf          # no phase crossing below the crossover


def test_loop_margins_agree_with_python_control(ref_design, ref_plant_analysis, cfg):
    """The actuator-input loop of the reference design: python-control's FRD margins agree."""
    w = cfg.analysis.omega_rad_s
    ag, bg, cg, _ = plant_side(ref_plant_analysis, cfg.analysis)
    g = frequency_response(ag, bg, cg, np.zeros((cg.shape[0], 1)), w)[:, :, 0]
    g = g * np.exp(-1j * w * cfg.delay_s)[:, None]
    fb = linear_controller(ref_design.law).feedback_part()
    kc = frequency_response(fb.a, fb.b_y, fb.c, fb.d_y, w)[:, 0, :]
    lu = -(kc * g).sum(axis=1)
    mine = loop_margins(lu, w)
    gm, pm, *_ = ct.stability_margins(ct.frd(lu, w, smooth=True), returnall=True)
    up = [20 * math.log10(x) for x in np.atleast_1d(gm) if x > 1]
    assert mine.gain_increase_db == pytest.approx(min(up), abs=0.05)
    assert mine.phase_margin_deg == pytest.approx(min(abs(x) for x in np.atleast_1d(pm)), abs=0.1)
    assert mine.phase_margin_deg == pytest.approx(ref_design.analysis.margins["actuator"].phase_margin_deg,
                                                  abs=1e-9)


def test_reference_point_meets_every_requirement(ref_design):
    """The published point (15 000 ft, 500 ft/s, xcg 0.30): every requirement of issue 3."""
    assert ref_design.passed, [str(c) for c in ref_design.failures]
    an = ref_design.analysis
    assert an.stable
    assert all(min(m.gain_increase_db, m.gain_reduction_db) >= 6.0 for m in an.margins.values())
    assert all(m.phase_margin_deg >= 45.0 for m in an.margins.values())
    assert set(an.margins) == {"actuator", "vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g"}
    assert an.disk_gain_margin_db >= 6.0
    assert 0.35 <= an.short_period.zeta <= 1.30
    assert 0.28 <= an.cap <= 3.6


def test_reference_step_follows_the_command_model(ref_design):
    """The Nz step follows M(s) delayed by 80 ms within 0.06 g over 0-3 s (the residual is the
    80 ms Pade mismatch and the sensor lags), rises 10-90 % in under 1 s with at most 10 %
    overshoot."""
    s = ref_design.analysis.step
    m = model_step_response(ref_design.law, s.t_s)
    k3 = s.t_s <= 3.0
    assert np.max(np.abs(s.nz_g[k3] - m[k3])) < 0.06
    assert s.rise_time_s < 1.0
    assert s.overshoot_pct < 10.0


@pytest.mark.xfail(strict=True, reason="issue 11, measured: Nz 5 s after a 1 g step is 0.958 g at "
                   "15 000 ft / 500 ft/s (c_V times the speed lost, about 0.01 g, and 0.024 g from "
                   "the generator's slow pair re-damped to zeta 0.25 so that it sits left of -0.005 1/s)")
def test_reference_step_error_at_5_s(ref_design):
    """Within 0.02 g of the command 5 s after a 1 g step (design-reference sec. 5, item 9)."""
    assert abs(ref_design.analysis.step.error_at_5s_g) < 0.02


def test_stick_force_gradients(ref_design, cfg):
    """Per g: the pilot-path gradient (5 lbf/g = 22.2 N/g) divided by the Nz reached at 5 s,
    inside the MIL-F-8785C Table V Level 1 band of about 3-7 lbf/g (13.3-31.1 N/g);
    per knot: stable sign (pull, i.e. positive, to fly slower), 5 lbf/g * c_V * 0.5144 (m/s)/kt."""
    an = ref_design.analysis
    assert an.stick_force_per_g_n == pytest.approx(22.241 / (1.0 + an.step.error_at_5s_g), rel=1e-3)
    assert 3.0 * 4.44822 <= an.stick_force_per_g_n <= 7.0 * 4.44822
    assert an.stick_force_per_knot_n == pytest.approx(22.241 * cfg.speed_term_g_per_mps * 0.514444, rel=1e-3)
    assert an.stick_force_per_knot_n < 0     # push force per knot faster = pull to slow
