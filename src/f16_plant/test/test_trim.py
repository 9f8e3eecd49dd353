"""Trim: the Russell 2003 point, each trim kind's constraints, infeasible requests."""

import math

import numpy as np
import pytest
from f16_plant.units import DEG, LBF

from f16_plant import F16Plant, TrimError, nominal, trim

# Russell 2003 hi-fi trim at 15 000 ft, 500 ft/s, xcg 0.30, LEF from the alpha law
# (f16-validation-numbers.md, recomputed from the distributed C model).
RUSSELL = dict(alpha_deg=4.53071, thrust_lbf=2109.413, elevator_deg=-2.24415,
               aileron_deg=-0.09358, rudder_deg=0.09447, lef_deg=6.2816)


def test_russell_trim_with_russell_settings(trim_russell):
    """Russell's own settings: agree to 0.01 deg (measured 0.0006 deg alpha, 0.0002 deg
    elevator, 0.25 lbf thrust). The rest: our trim solves beta = 0 with bank free (0.76 deg)
    where Russell's least-squares trim holds wings level."""
    tr = trim_russell
    assert math.degrees(tr.alpha_rad) == pytest.approx(RUSSELL["alpha_deg"], abs=0.01)
    assert math.degrees(tr.elevator_rad) == pytest.approx(RUSSELL["elevator_deg"], abs=0.01)
    assert math.degrees(tr.aileron_rad) == pytest.approx(RUSSELL["aileron_deg"], abs=0.01)
    assert math.degrees(tr.rudder_rad) == pytest.approx(RUSSELL["rudder_deg"], abs=0.01)
    assert math.degrees(tr.lef_rad) == pytest.approx(RUSSELL["lef_deg"], abs=0.01)
    assert tr.thrust_n / LBF == pytest.approx(RUSSELL["thrust_lbf"], abs=1.0)
    assert tr.residual_norm < 1e-10


def test_russell_trim_with_project_decisions(trim_nominal):
    """ISA (0.16 % less dense than the S&L fit at 15 000 ft), g(h) and 20 500 lb move alpha by
    +0.005 deg and thrust by -1.5 lbf (measured): within 0.02 deg and 5 lbf of Russell."""
    tr = trim_nominal
    assert math.degrees(tr.alpha_rad) == pytest.approx(RUSSELL["alpha_deg"], abs=0.02)
    assert math.degrees(tr.elevator_rad) == pytest.approx(RUSSELL["elevator_deg"], abs=0.02)
    assert tr.thrust_n / LBF == pytest.approx(RUSSELL["thrust_lbf"], abs=5.0)
    assert 0.0 < tr.throttle < 0.77 and tr.engine


def _assert_equilibrium(tr, params):
    xdot = F16Plant(params).derivative(tr.x, tr.u, thrust_n=tr.thrust_override_n)
    np.testing.assert_allclose(xdot[10:13], 0.0, atol=1e-8)  # p, q, r steady
    assert tr.residual_norm < 1e-8
    return xdot


def test_climb(params):
    tr = trim(params, altitude_m=3000.0, airspeed_mps=200.0, gamma_rad=5 * DEG)
    xdot = _assert_equilibrium(tr, params)
    assert -xdot[2] / tr.airspeed_mps == pytest.approx(math.sin(5 * DEG), abs=1e-9)
    assert tr.kind == "climb"


def _assert_level_turn_kinematics(tr, params, turn_rate_rps):
    """Steady level turn: the CG's specific force is a - g with a = V psi_dot horizontal and
    V_dot = 0, so |f_cg| = sqrt((V psi_dot)^2 + g(h)^2) exactly."""
    out = F16Plant(params.replace(accel_pos_b_m=(0.0, 0.0, 0.0))).outputs(tr.x, tr.u)
    f = math.hypot(out.fx_acc_mps2, out.fy_acc_mps2, out.fz_acc_mps2)
    assert f == pytest.approx(math.hypot(tr.airspeed_mps * turn_rate_rps, out.gravity_mps2), rel=1e-7)


def test_turn_at_given_rate(params):
    tr = trim(params, altitude_m=3000.0, airspeed_mps=200.0, turn_rate_rps=0.1)
    _assert_equilibrium(tr, params)
    _assert_level_turn_kinematics(tr, params, turn_rate_rps=0.1)


def test_turn_at_given_bank(params):
    tr = trim(params, altitude_m=3000.0, airspeed_mps=200.0, bank_rad=60 * DEG)
    _assert_equilibrium(tr, params)
    assert tr.phi_rad == pytest.approx(60 * DEG, abs=1e-12)
    _assert_level_turn_kinematics(tr, params, turn_rate_rps=tr.turn_rate_rps)
    # point-mass psi_dot = g tan(mu) / V holds for the wind-axis bank mu, not the body bank:
    # with alpha = 4 deg they differ (measured 0.0824 vs 0.0848 rad/s); only a sanity bound here
    assert tr.turn_rate_rps == pytest.approx(9.797 * math.tan(60 * DEG) / 200.0, rel=0.05)


def test_pull_up(params):
    tr = trim(params, altitude_m=3000.0, airspeed_mps=200.0, nz_g=4.0)
    xdot = F16Plant(params).derivative(tr.x, tr.u)
    assert tr.nz_g == pytest.approx(4.0, abs=1e-9)
    assert xdot[11] == pytest.approx(0.0, abs=1e-8)  # q_dot = 0 instantaneously
    # q = (n - 1) g / V for the point mass; the lift axis is not the body z axis: within 3 %
    assert tr.q_rps == pytest.approx(3.0 * 9.797 / 200.0, rel=0.03)
    assert tr.phi_rad == 0.0 and abs(tr.beta_rad) < 1 * DEG


def test_weight_and_cg_sweep_changes_trim_as_expected(params):
    """Heavier: more alpha; aft CG: less nose-down elevator needed (relaxed stability)."""
    base = trim(params, altitude_m=6000.0, airspeed_mps=180.0)
    heavy = trim(params.with_weight_factor(1.2), altitude_m=6000.0, airspeed_mps=180.0)
    aft = trim(params.with_xcg(0.38), altitude_m=6000.0, airspeed_mps=180.0)
    assert heavy.alpha_rad > base.alpha_rad * 1.15
    assert aft.elevator_rad > base.elevator_rad


def test_beyond_thrust_names_the_throttle():
    with pytest.raises(TrimError, match="throttle at 1.00") as e:
        trim(nominal(), altitude_m=12000.0, airspeed_mps=60.0)
    assert "throttle" in e.value.limits


def test_infeasible_pull_up_is_an_error():
    with pytest.raises(TrimError, match="no trim for pull_up"):
        trim(nominal(), altitude_m=3000.0, airspeed_mps=100.0, nz_g=8.0)


@pytest.mark.parametrize("kw,match", [
    (dict(airspeed_mps=-10.0), "airspeed_mps"), (dict(airspeed_mps=math.nan), "finite"),
    (dict(altitude_m=40000.0), "altitude_m"), (dict(gamma_rad=70 * DEG), "gamma"),
    (dict(nz_g=3.0, bank_rad=0.5), "at most one"), (dict(bank_rad=89 * DEG), "bank"),
    (dict(nz_g=12.0), "nz_g")])
def test_bad_requests(kw, match):
    args = dict(altitude_m=3000.0, airspeed_mps=150.0) | kw
    with pytest.raises(ValueError, match=match):
        trim(nominal(), **args)
