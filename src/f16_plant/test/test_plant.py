"""Plant wiring: bad input, flags, batch = scalar, thrust bypass, measured outputs."""

import math

import numpy as np
import pytest
from f16_plant.aero import coefficients_checked
from f16_plant.frames import body_velocity
from f16_plant.state import U_THROTTLE

from f16_plant import EnvelopeError, F16Plant, status


@pytest.fixture(scope="module")
def plant(params):
    return F16Plant(params)


@pytest.mark.parametrize("where,value", [("x", math.nan), ("x", math.inf), ("u", math.nan),
                                         ("u", -math.inf)])
def test_nonfinite_state_or_command_raises(plant, trim_nominal, where, value):
    x, u = trim_nominal.x.copy(), trim_nominal.u.copy()
    (x if where == "x" else u)[3 if where == "x" else 1] = value
    with pytest.raises(EnvelopeError, match="NaN or Inf"):
        plant.derivative(x, u)
    with pytest.raises(EnvelopeError, match="NaN or Inf"):
        plant.step(x, u, 0.01)


def test_alpha_outside_database_raises(plant, trim_nominal):
    x = trim_nominal.x.copy()
    x[3:6] = body_velocity(150.0, math.radians(95.0), 0.0)
    with pytest.raises(EnvelopeError, match=r"angle of attack.*alpha=95.00 deg"):
        plant.derivative(x, trim_nominal.u)


def test_negative_forward_speed_is_outside_the_database(plant, trim_nominal):
    """u < 0 (flying backwards) is alpha = 180 deg: outside the database, raised."""
    x = trim_nominal.x.copy()
    x[3] = -150.0
    with pytest.raises(EnvelopeError, match="angle of attack"):
        plant.derivative(x, trim_nominal.u)


def test_zero_airspeed_raises(plant, trim_nominal):
    x = trim_nominal.x.copy()
    x[3:6] = 0.0
    with pytest.raises(EnvelopeError, match="airspeed below"):
        plant.derivative(x, trim_nominal.u)


def test_altitude_outside_atmosphere_raises(plant, trim_nominal):
    x = trim_nominal.x.copy()
    x[2] = -40000.0
    with pytest.raises(EnvelopeError, match="altitude"):
        plant.derivative(x, trim_nominal.u)


@pytest.mark.parametrize("thr,clamped", [(1.5, 1.0), (-0.2, 0.0)])
def test_throttle_outside_0_1_is_clamped_with_flag(plant, trim_nominal, thr, clamped):
    u = trim_nominal.u.copy()
    u[U_THROTTLE] = thr
    out = plant.outputs(trim_nominal.x, u)
    assert out.flags & status.THROTTLE_CLAMPED
    u2 = u.copy()
    u2[U_THROTTLE] = clamped
    np.testing.assert_array_equal(plant.derivative(trim_nominal.x, u), plant.derivative(trim_nominal.x, u2))
    assert not plant.outputs(trim_nominal.x, u2).flags & status.THROTTLE_CLAMPED


def test_bad_shapes_and_dt(plant, trim_nominal):
    with pytest.raises(ValueError, match=r"x: expected shape \(19,\)"):
        plant.derivative(trim_nominal.x[:10], trim_nominal.u)
    with pytest.raises(ValueError, match="dt_s"):
        plant.step(trim_nominal.x, trim_nominal.u, 0.05)
    with pytest.raises(ValueError, match="xs, us"):
        plant.step_batch(trim_nominal.x[None, :], np.zeros((2, 4)), 0.01)


def test_batch_equals_scalar_and_isolates_a_bad_row(plant, trim_nominal):
    rng = np.random.default_rng(1)
    xs = np.tile(trim_nominal.x, (5, 1))
    xs[:, 3:6] *= 1 + 0.01 * rng.standard_normal((5, 3))
    us = np.tile(trim_nominal.u, (5, 1))
    xs[3, 4] = math.nan
    out, flags = plant.step_batch(xs, us, 0.01)
    for i in (0, 1, 2, 4):
        xi, fi = plant.step(xs[i], us[i], 0.01)
        np.testing.assert_array_equal(out[i], xi)
        assert flags[i] == fi
    assert flags[3] & status.NONFINITE
    np.testing.assert_array_equal(out[3], xs[3])


def test_thrust_bypass_equals_engine_at_same_thrust(plant, trim_nominal):
    xd_engine = plant.derivative(trim_nominal.x, trim_nominal.u)
    t_engine = plant.outputs(trim_nominal.x, trim_nominal.u).thrust_n
    xd_bypass = plant.derivative(trim_nominal.x, trim_nominal.u, thrust_n=t_engine)
    np.testing.assert_allclose(np.delete(xd_bypass, 13), np.delete(xd_engine, 13), atol=1e-12)
    assert xd_bypass[13] == 0.0  # power state frozen when bypassed
    with pytest.raises(EnvelopeError):
        plant.derivative(trim_nominal.x, trim_nominal.u, thrust_n=math.nan)


def test_specific_force_in_level_trim_is_aero_plus_thrust_over_mass(params, plant, trim_nominal):
    tr = trim_nominal
    out = plant.outputs(tr.x, tr.u)
    c, _ = coefficients_checked(math.degrees(tr.alpha_rad), 0.0, math.degrees(tr.elevator_rad),
                                math.degrees(tr.aileron_rad), math.degrees(tr.rudder_rad),
                                math.degrees(tr.lef_rad), 0, 0, 0, tr.airspeed_mps, params)
    qs = out.qbar_pa * params.wing_area_m2
    assert out.fz_acc_mps2 == pytest.approx(qs * c[2] / params.mass_kg, rel=1e-12)
    assert out.fx_acc_mps2 == pytest.approx((qs * c[0] + out.thrust_n) / params.mass_kg, rel=1e-12)
    assert out.nz_g == pytest.approx(-out.fz_acc_mps2 / 9.80665, rel=1e-12)
    assert out.alt_m == pytest.approx(tr.altitude_m) and out.vt_mps == pytest.approx(tr.airspeed_mps)


def test_accelerometer_lever_arm_in_a_pull_up(params):
    """Pull-up (q steady): accelerometer 15 ft ahead reads f_x(cg) - q^2 x_a, same f_z."""
    from f16_plant import trim
    tr = trim(params, altitude_m=3000.0, airspeed_mps=180.0, nz_g=4.0)
    at_cg = F16Plant(params.replace(accel_pos_b_m=(0.0, 0.0, 0.0))).outputs(tr.x, tr.u)
    ahead = F16Plant(params).outputs(tr.x, tr.u)
    xa = params.accel_pos_b_m[0]
    assert xa == pytest.approx(4.572)
    assert ahead.fx_acc_mps2 - at_cg.fx_acc_mps2 == pytest.approx(-tr.q_rps**2 * xa, rel=1e-6, abs=1e-9)
    assert ahead.fz_acc_mps2 == pytest.approx(at_cg.fz_acc_mps2, abs=1e-6)
