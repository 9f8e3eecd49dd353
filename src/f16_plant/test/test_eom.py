"""Rigid body checks independent of the aero data: free fall, torque-free rotation."""

import numpy as np
import pytest
from f16_plant.eom import rigid_body_derivative
from f16_plant.frames import dcm_b_from_ned, quat_from_euler


def rk4(f, x, dt, n):
    for _ in range(n):
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[6:10] /= np.linalg.norm(x[6:10])
    return x


def initial(omega):
    x = np.zeros(13)
    x[0:3] = (100.0, -50.0, -3000.0)
    x[6:10] = quat_from_euler(0.4, 0.3, -1.0)
    v_ned = np.array([120.0, 30.0, -5.0])
    x[3:6] = dcm_b_from_ned(x[6:10]) @ v_ned
    x[10:13] = omega
    return x, v_ned


@pytest.mark.parametrize("omega", [(0.0, 0.0, 0.0), (0.3, -0.2, 0.5)])
def test_zero_force_is_exact_free_fall(params, omega):
    """No aero, no thrust, constant g: NED position p0 + v0 t + g t^2/2, whatever the body
    does. Without rotation RK4 is exact for the quadratic (round-off only); with rotation the
    body-axis velocity rotates and RK4 has O(dt^4) error, still < 1e-6 m after 10 s at 10 ms."""
    g = 9.81
    x0, v0 = initial(np.array(omega))
    zero = np.zeros(3)

    def f(x):
        return rigid_body_derivative(x, zero, zero, g, params.packed)[0]

    t = 10.0
    x = rk4(f, x0, 0.01, 1000)
    want = x0[0:3] + v0 * t + 0.5 * np.array([0, 0, g]) * t**2
    np.testing.assert_allclose(x[0:3], want, atol=1e-9 if not any(omega) else 1e-6)
    v_ned = dcm_b_from_ned(x[6:10]).T @ x[3:6]
    np.testing.assert_allclose(v_ned, v0 + np.array([0, 0, g * t]), atol=1e-9 if not any(omega) else 1e-7)


def test_torque_free_rotation_conserves_momentum_and_energy(params):
    """Zero moment, engine rotor included: inertial angular momentum (I w + h_eng) and the
    rotational energy w.I w / 2 are invariants; 60 s of RK4 at 10 ms keeps them to 1e-9."""
    x0, _ = initial(np.array([0.8, -0.4, 0.6]))
    zero = np.zeros(3)
    p = params
    inertia = np.array([[p.ixx_kgm2, 0, -p.ixz_kgm2], [0, p.iyy_kgm2, 0], [-p.ixz_kgm2, 0, p.izz_kgm2]])
    h_eng = np.array([p.engine_momentum_kgm2_s, 0, 0])
    assert h_eng[0] > 200  # the gyroscopic term is really in the test

    def invariants(x):
        w = x[10:13]
        h_ned = dcm_b_from_ned(x[6:10]).T @ (inertia @ w + h_eng)
        return h_ned, 0.5 * w @ inertia @ w

    def f(x):
        # gravity 0: a pure rotation test
        return rigid_body_derivative(x, zero, zero, 0.0, p.packed)[0]

    h0, e0 = invariants(x0)
    x = rk4(f, x0, 0.01, 6000)
    h1, e1 = invariants(x)
    np.testing.assert_allclose(h1, h0, rtol=0, atol=1e-9 * np.linalg.norm(h0))
    assert e1 == pytest.approx(e0, rel=1e-9)
