"""Linearisation and modes against Russell 2003's published hi-fi numbers."""

import control as ct
import numpy as np
import pytest
from f16_plant.linearize import REL_STEP
from f16_plant.modes import _pair, lateral_modes, longitudinal_modes
from f16_plant.state import IF, flight_from_state, state_from_flight
from f16_plant.units import FT

from f16_plant import F16Plant, linearize, nominal, russell_2003

# Russell manual pp. 22-25 (FindF16Dynamics.m), h = 15 000 ft, V = 500 ft/s, xcg 0.30
SP = (1.0661, 0.72986)  # wn rad/s, zeta; -0.77811 +- 0.7288j
PHUGOID = (6.8442e-2, 5.2320e-2)  # -3.5809e-3 +- 6.8349e-2j
DUTCH_ROLL = (2.5422, 0.12401)  # -0.31526 +- 2.5225j
ROLL, SPIRAL = -2.0905, -1.6981e-2


def long_pairs(lin):
    """SP and phugoid of the 5-state (V, alpha, q, theta, h) model: Russell's state set
    includes altitude, and the density gradient raises the phugoid frequency by 6 %."""
    ev = np.linalg.eigvals(lin.longitudinal(include_altitude=True).A)
    ev = ev[np.argsort(np.abs(ev))]
    ph = _pair("phugoid", *sorted(ev[1:3], key=lambda e: -e.imag))
    sp = _pair("short period", *sorted(ev[3:5], key=lambda e: -e.imag))
    return sp, ph


def test_modes_with_project_decisions_within_2_percent(trim_nominal_bypass):
    """Project decisions (ISA, g(h), 20 500 lb, Heng 160, intended CZq LEF term), thrust as an
    input as in Russell. Measured: SP wn +0.00 %, zeta +0.15 %; phugoid wn -0.19 %, zeta +0.31 %.
    ISA vs the S&L air-data fit (0.16 % density) and g(h) explain the phugoid part; the SP zeta
    part is the intended dCZq_lef term (Russell's code uses dCz_lef there: a different Z_q).
    Heng does not enter the decoupled longitudinal model."""
    sp, ph = long_pairs(linearize(trim_nominal_bypass, nominal()))
    assert sp.wn_rad_s == pytest.approx(SP[0], rel=0.02)
    assert sp.zeta == pytest.approx(SP[1], rel=0.02)
    assert ph.wn_rad_s == pytest.approx(PHUGOID[0], rel=0.02)
    assert ph.zeta == pytest.approx(PHUGOID[1], rel=0.02)


def test_modes_with_russell_settings_within_half_a_percent(trim_russell):
    """Russell's settings leave only the CZq decision (and the 0.76-deg trim bank of our
    zero-sideslip trim): measured SP wn +0.12 %, zeta +0.21 %, phugoid wn -0.12 %, zeta +0.36 %."""
    sp, ph = long_pairs(linearize(trim_russell, russell_2003()))
    for got, want in ((sp.wn_rad_s, SP[0]), (sp.zeta, SP[1]), (ph.wn_rad_s, PHUGOID[0]),
                      (ph.zeta, PHUGOID[1])):
        assert got == pytest.approx(want, rel=0.005)


def test_published_v_dot_row(trim_russell):
    """A row of V_dot in ft/s^2 per (ft, rad, ft/s, rad): published [1.074e-4, -32.17, -1.321e-2,
    -2.669, -1.186]. Measured alpha -2.678 (0.3 %); the q entry (-1.249, 5 %) depends on Z_q
    through sin(alpha), i.e. on the CZq term Russell's code gets wrong, so it is not compared."""
    lin = linearize(trim_russell, russell_2003())
    a = lin.longitudinal(include_altitude=True).A
    assert a[0, 4] == pytest.approx(1.074e-4, rel=0.01)  # per ft = per m
    assert a[0, 3] / FT == pytest.approx(-32.17, rel=1e-3)
    assert a[0, 0] == pytest.approx(-1.321e-2, rel=0.01)
    assert a[0, 1] / FT == pytest.approx(-2.669, rel=0.005)


def test_lateral_modes_with_russell_settings(trim_russell):
    """Published lateral roots (one source): Dutch roll within 0.1 %, roll 0.01 %. We reproduce
    the -1.6981e-2 root as the spiral to 4 digits; the doc labels -1.3206e-2 as the spiral,
    which our 4-state (beta, p, r, phi) model does not have."""
    modes = lateral_modes(linearize(trim_russell, russell_2003()).lateral())
    assert modes["dutch_roll"].wn_rad_s == pytest.approx(DUTCH_ROLL[0], rel=0.005)
    assert modes["dutch_roll"].zeta == pytest.approx(DUTCH_ROLL[1], rel=0.005)
    assert modes["roll"].eigenvalues[0].real == pytest.approx(ROLL, rel=0.005)
    assert modes["spiral"].eigenvalues[0].real == pytest.approx(SPIRAL, rel=0.005)


def test_engine_adds_phugoid_damping(trim_nominal):
    """With the engine, thrust falls with speed at this power (dT/dV < 0): phugoid damping goes
    up (measured zeta 0.0766 vs 0.0550 for the 4-state model)."""
    lin = linearize(trim_nominal, nominal())
    ph = longitudinal_modes(lin.longitudinal())["phugoid"]
    assert lin.trim.engine and 0.06 < ph.zeta < 0.10


def test_step_size_converged(trim_nominal):
    """Halving the central-difference step changes A by < 1e-6 of its largest entry."""
    import f16_plant.linearize as linmod
    a1 = linearize(trim_nominal, nominal()).a
    try:
        linmod.REL_STEP = REL_STEP / 2
        a2 = linearize(trim_nominal, nominal()).a
    finally:
        linmod.REL_STEP = REL_STEP
    assert np.max(np.abs(a1 - a2)) < 1e-6 * np.max(np.abs(a1))


def test_nz_output_and_long_model_structure(trim_nominal):
    long = linearize(trim_nominal, nominal()).longitudinal()
    assert long.input_labels == ["elevator_rad", "power_pct"]
    assert long.output_labels[0] == "nz_g"
    # elevator down (positive) gives an immediate negative Nz (the non-minimum-phase tail)
    assert long.D[0, 0] < 0
    # static gain: Nz per alpha close to qbar S CL_alpha / W > 0
    assert long.C[0, 1] > 5.0


def test_small_perturbation_nonlinear_matches_linear(params, trim_nominal):
    """+1 m/s airspeed from trim, 60 s open loop (engine and actuators in): the full linear
    model predicts the nonlinear phugoid to within 2 % of the perturbation (second-order terms
    of a 0.7 % speed perturbation)."""
    lin = linearize(trim_nominal, params)
    xf0 = flight_from_state(trim_nominal.x)
    dxf = np.zeros_like(xf0)
    dxf[IF["vt_mps"]] = 1.0
    n, dt = 6000, 0.01
    th = F16Plant(params).simulate(state_from_flight(xf0 + dxf), np.tile(trim_nominal.u, (n, 1)), dt)
    sys = lin.full()
    t = np.arange(n + 1) * dt
    resp = ct.initial_response(sys, T=t, X0=dxf)
    dv_lin = resp.states[IF["vt_mps"]]
    dv_nl = th.output("vt_mps") - trim_nominal.airspeed_mps
    assert np.max(np.abs(dv_nl - dv_lin)) < 0.02
    assert dv_nl.min() < -0.5  # the phugoid really swings (not a flat line)


def test_trim_held_60_s_does_not_drift(params, trim_nominal):
    """From the trim (residual 1e-16) nothing may move beyond round-off growth of a stable
    phugoid over 60 s: |dV| < 1e-6 m/s, |dalpha| < 1e-8 rad, |dh| < 1e-4 m."""
    th = F16Plant(params).simulate(trim_nominal.x, np.tile(trim_nominal.u, (6000, 1)), 0.01)
    assert np.max(np.abs(th.output("vt_mps") - trim_nominal.airspeed_mps)) < 1e-6
    assert np.max(np.abs(th.output("alpha_rad") - trim_nominal.alpha_rad)) < 1e-8
    assert np.max(np.abs(th.output("alt_m") - trim_nominal.altitude_m)) < 1e-4


def test_real_root_pair_description():
    m = _pair("x", complex(-2.0), complex(-0.5))
    assert m.wn_rad_s == pytest.approx(1.0) and m.zeta == pytest.approx(1.25)
    assert m.time_constants_s == pytest.approx((0.5, 2.0))
    div = _pair("x", complex(0.3), complex(-1.0))
    assert np.isnan(div.wn_rad_s)
