"""Estimator blocks against analytic cases and the plant's own equations."""

import math

import numpy as np
import pytest
from f16_estimator.filter import ComplementaryFilter, blend_time_constant
from f16_estimator.kinematics import alpha_rate, cg_specific_force
from f16_estimator.model_aoa import ModelAoa
from f16_estimator.monitor import MonitorSettings, VaneMonitor
from f16_plant.plant import IY, evaluate
from f16_plant.state import FLIGHT_NAMES, flight_derivative, flight_from_state, state_from_flight

from f16_plant import nominal, trim

P = nominal()


@pytest.fixture(scope="module")
def base():
    return trim(P, altitude_m=4572.0, airspeed_mps=152.4)


def random_states(base, n=20, seed=0):
    rng = np.random.default_rng(seed)
    xf0 = flight_from_state(base.x)
    for _ in range(n):
        xf = xf0.copy()
        for name, lo, hi in (("alpha_rad", -0.05, 0.35), ("beta_rad", -0.1, 0.1), ("p_rps", -1, 1),
                             ("q_rps", -0.5, 0.5), ("r_rps", -0.3, 0.3), ("phi_rad", -1, 1),
                             ("theta_rad", -0.5, 0.5), ("vt_mps", 120, 220), ("elevator_rad", -0.2, 0.1),
                             ("lef_rad", 0.0, 0.4)):
            xf[FLIGHT_NAMES.index(name)] = rng.uniform(lo, hi)
        yield state_from_flight(xf)


def truth(x, u):
    xdot, _, y = evaluate(x, u, P.packed, math.nan)
    fd = flight_derivative(x, xdot)
    omega, omega_dot = x[10:13], xdot[10:13]
    f_acc = np.array([y[IY["fx_acc_mps2"]], y[IY["fy_acc_mps2"]], y[IY["fz_acc_mps2"]]])
    return y, fd, omega, omega_dot, f_acc


def test_kinematic_rate_equals_the_models_alpha_derivative(base):
    """At 20 random states (alpha -3..20 deg, beta +-6 deg, rates up to 1 rad/s, bank +-57 deg)
    the kinematic formula with the CG specific force gives the plant's alpha_dot to 1e-9."""
    for x in random_states(base):
        y, fd, om, omd, f_acc = truth(x, base.u)
        f_cg = cg_specific_force(f_acc, om, omd, np.array(P.accel_pos_b_m))
        got = alpha_rate(y[IY["alpha_rad"]], y[IY["beta_rad"]], *om, f_cg[0], f_cg[2], y[IY["theta_rad"]],
                         y[IY["phi_rad"]], y[IY["vt_mps"]], y[IY["gravity_mps2"]])
        want = fd[FLIGHT_NAMES.index("alpha_rad")]
        assert got == pytest.approx(want, rel=1e-9, abs=1e-11)


def test_model_aoa_inverts_the_z_force(base):
    """With the exact database (cz_scale 1) the Z-force inversion returns the true alpha to
    1e-6 rad at random states; with cz_scale 1.05 it is off by about 5 % of alpha - alpha_0."""
    exact, biased = ModelAoa(P, 1.0), ModelAoa(P, 1.05)
    for x in random_states(base, seed=1):
        y, fd, om, omd, f_acc = truth(x, base.u)
        f_cg = cg_specific_force(f_acc, om, omd, np.array(P.accel_pos_b_m))
        args = (f_cg[2], y[IY["qbar_pa"]], y[IY["vt_mps"]], y[IY["beta_rad"]], x[14], x[17], om[1])
        a, ok = exact.solve(*args, guess=y[IY["alpha_rad"]] + 0.05)
        assert ok and a == pytest.approx(y[IY["alpha_rad"]], abs=1e-6)
        ab, ok = biased.solve(*args, guess=a)
        assert ok and abs(ab - a) < 0.07 * abs(a) + math.radians(0.5)


def test_model_aoa_no_root_and_several_roots():
    m = ModelAoa(P, 1.0)
    a, ok = m.solve(-9.8 * 50, 1000.0, 60.0, 0.0, 0.0, 0.0, 0.0, 0.1)    # 50 g at 1 kPa: no alpha does it
    assert not ok and math.isnan(a)
    # a guess 20 deg from the root: no sign change in +-4 deg, the -10..45 deg scan finds it (the
    # database's C_Z falls monotonically over the scan here, so one root), as scipy's brentq does
    import scipy.optimize
    from f16_estimator.model_aoa import SCAN_DEG, XTOL_DEG, _residual

    target = -0.9
    az = target * 9000.0 * P.wing_area_m2 / P.mass_kg
    a, ok = m.solve(az, 9000.0, 150.0, 0.0, 0.0, 0.0, 0.0, math.radians(30.0))
    args = (0.0, 0.0, 0.0, 0.0, 150.0, P.mass_kg * az / (9000.0 * P.wing_area_m2), 1.0, P.packed)
    i = int(np.nonzero(np.diff(np.sign([_residual(x, *args) for x in SCAN_DEG])))[0][0])
    ref = round(scipy.optimize.brentq(_residual, SCAN_DEG[i], SCAN_DEG[i + 1], args=args, xtol=XTOL_DEG), 9)
    assert ok and a == math.radians(ref) and 5.0 < ref < 15.0


@pytest.mark.parametrize("order", [1, 2])
def test_filter_weights_add_to_one(order):
    """Linearity: the response to (sin wt, 0) plus the response to (0, w cos wt) is sin wt within
    1 % of the amplitude (the inputs are held over each 10 ms frame: w dt / 2 = 1 % of phase);
    a consistent ramp is followed within one frame of the ramp (the same hold)."""
    dt, w = 0.01, 2.0
    t = np.arange(0, 20, dt)
    f1, f2 = ComplementaryFilter(1.0, dt, order=order), ComplementaryFilter(1.0, dt, order=order)
    f1.reset(0.0)
    f2.reset(0.0)
    s = np.array([f1.step(np.sin(w * tk), 0.0) + f2.step(0.0, w * np.cos(w * (tk + dt / 2))) for tk in t])
    assert np.max(np.abs(s[500:] - np.sin(w * (t[500:] + dt)))) < 1e-2
    f = ComplementaryFilter(1.0, dt, order=order)
    f.reset(0.0)
    for k in range(1000):
        out = f.step(0.1 * k * dt, 0.1)
    assert out == pytest.approx(0.1 * 1000 * dt, abs=0.1 * dt)


def test_rate_bias_is_removed_by_the_second_order_filter():
    """Constant gyro bias 0.2 deg/s on the kinematic rate, true alpha constant: the shipped
    filter (its order, tau and zeta, from estimator.yaml) is within 0.2 deg after 10 s and
    converges to zero (design-reference check 13); the 1st-order filter keeps the steady error
    tau b. Halving the shipped damping (zeta 0.35) misses the 10 s (issue 13: it passed before)."""
    from f16_estimator.estimator import load_estimator_settings
    st = load_estimator_settings()
    tau = st.tau_s
    b, dt = math.radians(0.2), 0.01
    f2 = ComplementaryFilter(tau, dt, order=st.order, zeta=st.zeta)
    f1 = ComplementaryFilter(tau, dt, order=1)
    f2.reset(0.0)
    f1.reset(0.0)
    e2 = [f2.step(0.0, b) for _ in range(3000)]
    e1 = [f1.step(0.0, b) for _ in range(3000)]
    assert max(abs(x) for x in e2[1000:]) < math.radians(0.2)
    assert abs(e2[-1]) < math.radians(0.01)
    assert e1[-1] == pytest.approx(tau * b, rel=1e-3)


def test_blend_time_constant():
    assert blend_time_constant(1e-3, 1e-3) == pytest.approx(1.0)
    with pytest.raises(ValueError):
        blend_time_constant(0.0, 1.0)


@pytest.mark.parametrize(("cause", "vane", "est"), [
    ("residual", lambda k: 0.1 + (0.1 if k >= 50 else 0.0), lambda k: 0.1),
    ("range", lambda k: 0.1 if k < 50 else 2.0, lambda k: 0.1 if k < 50 else 2.0),
    ("dropout", lambda k: 0.1 if k < 50 else math.nan, lambda k: 0.1),
    ("stuck", lambda k: 0.1 + (0.0 if k >= 50 else 1e-3 * (k % 2)), lambda k: 0.1 + 0.001 * max(0, k - 50)),
])
def test_monitor_checks(cause, vane, est):
    m = VaneMonitor(MonitorSettings(), 0.01)
    for k in range(120):
        m.update(k * 0.01, vane(k), est(k))
    assert m.failed and m.cause == cause
    assert 0.5 <= m.t_fail <= 0.5 + 0.45
    m.reset()
    assert not m.failed


def test_monitor_rate_check_and_latch():
    m = VaneMonitor(MonitorSettings(residual_threshold_rad=1.0), 0.01)
    v = [0.1, 0.1, 0.2, 0.3, 0.4, 0.4, 0.4]               # 10 rad/s: not a vane
    for k, x in enumerate(v):
        m.update(k * 0.01, x, x)
    assert m.failed and m.cause == "rate"
    assert m.update(1.0, 0.1, 0.1)                         # latched


def test_filter_waits_for_a_finite_model_aoa():
    f = ComplementaryFilter(3.0, 0.01)
    assert math.isnan(f.step(math.nan, 0.0)) and not f.initialised
    assert f.step(0.1, 0.0) == pytest.approx(0.1)


@pytest.mark.parametrize("order", [1, 2])
def test_the_filter_is_the_designed_transfer_function(order):
    """With the shipped tau and zeta, the estimate's response to a model-AoA step (no rate) is
    F(s) = 1 / (tau s + 1) (first order) or (2 zeta w s + w^2) / (s^2 + 2 zeta w s + w^2), w = 1 /
    tau (design-reference 6.3), to 1e-6 of the step at every frame (exact ZOH discretisation of a
    step input). Halving the damping in the code (issue 13: it passed the suite) misses by 0.1."""
    import scipy.signal
    from f16_estimator.estimator import load_estimator_settings

    st = load_estimator_settings()
    dt, w = 0.01, 1.0 / st.tau_s
    f = ComplementaryFilter(st.tau_s, dt, order=order, zeta=st.zeta)
    f.reset(0.0)
    got = np.array([f.step(1.0, 0.0) for _ in range(3000)])
    num, den = ([w], [1.0, w]) if order == 1 else ([2 * st.zeta * w, w * w], [1.0, 2 * st.zeta * w, w * w])
    _, want = scipy.signal.step((num, den), T=dt * np.arange(3001))    # from t = 0
    np.testing.assert_allclose(got, want[1:], atol=1e-6)               # frame k: t = (k + 1) dt


def test_a_residual_between_the_suspect_and_declaration_thresholds_is_suspect_with_hysteresis():
    """Shipped thresholds 2 / 3 deg, clear at 1.5 deg: a 2.5 deg residual makes the vane suspect at
    its first sample and is never declared; 1.8 deg keeps the suspicion, 1.4 deg clears it."""
    from f16_estimator.estimator import load_estimator_settings

    ms = load_estimator_settings().monitor
    m = VaneMonitor(ms, 0.01)
    deg = math.radians
    for k, r in enumerate([0.0] * 50 + [2.5] * 100):
        m.update(k * 0.01, 0.1 + deg(r), 0.1)
        assert m.suspect == (k >= 50) and not m.failed
    m.update(1.5, 0.1 + deg(1.8), 0.1)
    assert m.suspect
    m.update(1.51, 0.1 + deg(1.4), 0.1)
    assert not m.suspect


def test_the_monitor_file_orders_its_thresholds():
    from f16_estimator.settings_schema import MonitorFile
    from pydantic import ValidationError

    good = {"residual_threshold_deg": 3.0, "suspect_threshold_deg": 2.0, "suspect_clear_deg": 1.5,
            "persistence_s": 0.1, "range_min_deg": -20.0, "range_max_deg": 90.0, "rate_max_deg_s": 200.0,
            "stuck_window_s": 0.4, "stuck_spread_deg": 0.005, "stuck_motion_deg": 1.0, "dropout_samples": 5}
    MonitorFile(**good)
    with pytest.raises(ValidationError, match="suspect_threshold_deg"):
        MonitorFile(**(good | {"suspect_threshold_deg": 3.5}))
