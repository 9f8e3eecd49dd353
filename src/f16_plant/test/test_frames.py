"""Frame transforms: orthonormal, composed, consistent with independent rotation matrices."""

import math

import numpy as np
import pytest

from f16_plant import frames as f


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


RNG = np.random.default_rng(7)
ANGLES = [tuple(v) for v in RNG.uniform([-3, -1.5, -3], [3, 1.5, 3], size=(20, 3))]


@pytest.mark.parametrize("phi,theta,psi", ANGLES)
def test_quaternion_dcm_equals_euler_321_product(phi, theta, psi):
    q = f.quat_from_euler(phi, theta, psi)
    dcm = f.dcm_b_from_ned(q)
    np.testing.assert_allclose(dcm, rx(phi) @ ry(theta) @ rz(psi), atol=1e-14)
    np.testing.assert_allclose(dcm @ dcm.T, np.eye(3), atol=1e-14)
    assert np.linalg.det(dcm) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(f.euler_from_quat(q), (phi, theta, psi), atol=1e-12)


def test_pitch_90_deg_is_not_singular():
    q = f.quat_from_euler(0.3, math.pi / 2, 0.1)
    assert np.all(np.isfinite(f.dcm_b_from_ned(q)))
    assert f.euler_from_quat(q)[1] == pytest.approx(math.pi / 2, abs=1e-7)
    qd = f.quat_derivative(q, np.array([0.1, 0.2, 0.3]))
    assert np.all(np.isfinite(qd)) and abs(np.dot(q, qd)) < 1e-15  # keeps |q| = 1


@pytest.mark.parametrize("alpha,beta", [(0.1, 0.05), (-0.3, 0.4), (1.2, -0.5)])
def test_wind_and_stability_axes(alpha, beta):
    v_b = f.body_velocity(150.0, alpha, beta)
    np.testing.assert_allclose(f.dcm_w_from_b(alpha, beta) @ v_b, [150.0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(f.wind_angles(v_b), (150.0, alpha, beta), atol=1e-12)
    w = f.dcm_w_from_b(alpha, beta)
    np.testing.assert_allclose(w, f.dcm_w_from_s(beta) @ f.dcm_s_from_b(alpha), atol=1e-15)
    np.testing.assert_allclose(w @ w.T, np.eye(3), atol=1e-14)
    # stability axes: x_s is the projection of the velocity on the body x-z plane
    v_s = f.dcm_s_from_b(alpha) @ v_b
    assert v_s[2] == pytest.approx(0.0, abs=1e-12)


def test_composition_body_ned_round_trip():
    q = f.quat_from_euler(*ANGLES[0])
    v_ned = np.array([10.0, -3.0, 2.0])
    v_b = f.dcm_b_from_ned(q) @ v_ned
    np.testing.assert_allclose(f.dcm_b_from_ned(q).T @ v_b, v_ned, atol=1e-13)
