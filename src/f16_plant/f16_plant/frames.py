"""Frames: earth (NED), body (FRD), stability and wind axes; quaternion attitude.

Conventions (Stevens & Lewis 3rd ed. sec. 1.3-1.8, 2.3): the unit quaternion q = (q0, q1, q2, q3),
q0 scalar, rotates NED into body axes; ``dcm_b_from_ned(q) @ v_ned = v_b``. Euler angles are
the 3-2-1 (yaw psi, pitch theta, roll phi) sequence, output only: the state uses the quaternion,
so pitch +-90 deg is not singular. Stability axes: body rotated by -alpha about y_b; wind axes:
stability rotated by beta about z_s, so that ``dcm_w_from_b @ v_b = (V, 0, 0)``.
"""

import math

import numpy as np
from numba import njit


@njit(cache=True)
def dcm_b_from_ned(q):
    """Direction-cosine matrix from NED to body for the unit quaternion ``q``."""
    q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
    return np.array([
        [q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2.0 * (q1 * q2 + q0 * q3), 2.0 * (q1 * q3 - q0 * q2)],
        [2.0 * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2.0 * (q2 * q3 + q0 * q1)],
        [2.0 * (q1 * q3 + q0 * q2), 2.0 * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3],
    ])


@njit(cache=True)
def quat_from_euler(phi_rad, theta_rad, psi_rad):
    """Unit quaternion (NED to body) for 3-2-1 Euler angles (rad)."""
    cf, sf = math.cos(0.5 * phi_rad), math.sin(0.5 * phi_rad)
    ct, st = math.cos(0.5 * theta_rad), math.sin(0.5 * theta_rad)
    cp, sp = math.cos(0.5 * psi_rad), math.sin(0.5 * psi_rad)
    return np.array([cf * ct * cp + sf * st * sp, sf * ct * cp - cf * st * sp,
                     cf * st * cp + sf * ct * sp, cf * ct * sp - sf * st * cp])


@njit(cache=True)
def euler_from_quat(q):
    """3-2-1 Euler angles (phi, theta, psi) in rad from a unit quaternion; psi in (-pi, pi]."""
    q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
    phi = math.atan2(2.0 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3)
    s = min(max(-2.0 * (q1 * q3 - q0 * q2), -1.0), 1.0)
    psi = math.atan2(2.0 * (q1 * q2 + q0 * q3), q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3)
    return phi, math.asin(s), psi


@njit(cache=True)
def quat_derivative(q, omega_b_rps):
    """dq/dt = 0.5 Omega(omega) q for body rates (p, q, r) in rad/s (S&L eq. 1.8-15)."""
    p, qr, r = omega_b_rps[0], omega_b_rps[1], omega_b_rps[2]
    return 0.5 * np.array([-p * q[1] - qr * q[2] - r * q[3], p * q[0] + r * q[2] - qr * q[3],
                           qr * q[0] - r * q[1] + p * q[3], r * q[0] + qr * q[1] - p * q[2]])


@njit(cache=True)
def dcm_s_from_b(alpha_rad):
    """Body to stability axes (rotation by alpha about y_b)."""
    ca, sa = math.cos(alpha_rad), math.sin(alpha_rad)
    return np.array([[ca, 0.0, sa], [0.0, 1.0, 0.0], [-sa, 0.0, ca]])


@njit(cache=True)
def dcm_w_from_s(beta_rad):
    """Stability to wind axes (rotation by beta about z_s)."""
    cb, sb = math.cos(beta_rad), math.sin(beta_rad)
    return np.array([[cb, sb, 0.0], [-sb, cb, 0.0], [0.0, 0.0, 1.0]])


@njit(cache=True)
def dcm_w_from_b(alpha_rad, beta_rad):
    """Body to wind axes: dcm_w_from_s(beta) @ dcm_s_from_b(alpha)."""
    return dcm_w_from_s(beta_rad) @ dcm_s_from_b(alpha_rad)


@njit(cache=True)
def wind_angles(v_b_mps):
    """(V_mps, alpha_rad, beta_rad) of the air-relative velocity in body axes (S&L eq. 2.3-6)."""
    u, v, w = v_b_mps[0], v_b_mps[1], v_b_mps[2]
    vt = math.sqrt(u * u + v * v + w * w)
    beta = math.asin(min(max(v / vt, -1.0), 1.0)) if vt > 0.0 else 0.0
    return vt, math.atan2(w, u), beta


@njit(cache=True)
def body_velocity(vt_mps, alpha_rad, beta_rad):
    """Body-axis velocity (u, v, w) in m/s from airspeed and wind angles."""
    cb = math.cos(beta_rad)
    return np.array([vt_mps * math.cos(alpha_rad) * cb, vt_mps * math.sin(beta_rad),
                     vt_mps * math.sin(alpha_rad) * cb])
