"""State, control and flight-coordinate vectors: the one definition of their order.

Plant state x (19): position NED (m), body velocity FRD (m/s), quaternion NED->body, body rates
(rad/s), engine power (percent), surface positions (rad), LEF position (rad) and the LEF
lead-lag state (rad). Controls u (4): throttle (0..1) and surface commands (rad).
Flight coordinates xf (18) replace (u, v, w) by (V, alpha, beta), the quaternion by Euler
angles and down by altitude; trim and linearisation work in them.
"""

import math

import numpy as np
from numba import njit

from f16_plant.frames import euler_from_quat, quat_from_euler, wind_angles

STATE_NAMES = ("north_m", "east_m", "down_m", "u_mps", "v_mps", "w_mps", "q0", "q1", "q2", "q3",
               "p_rps", "q_rps", "r_rps", "power_pct", "elevator_rad", "aileron_rad",
               "rudder_rad", "lef_rad", "lef_filter_rad")
CONTROL_NAMES = ("throttle", "elevator_cmd_rad", "aileron_cmd_rad", "rudder_cmd_rad")
FLIGHT_NAMES = ("vt_mps", "alpha_rad", "beta_rad", "phi_rad", "theta_rad", "psi_rad", "p_rps",
                "q_rps", "r_rps", "north_m", "east_m", "alt_m", "power_pct", "elevator_rad",
                "aileron_rad", "rudder_rad", "lef_rad", "lef_filter_rad")
N_STATE, N_CONTROL, N_FLIGHT = len(STATE_NAMES), len(CONTROL_NAMES), len(FLIGHT_NAMES)
IX = {n: i for i, n in enumerate(STATE_NAMES)}
IU = {n: i for i, n in enumerate(CONTROL_NAMES)}
IF = {n: i for i, n in enumerate(FLIGHT_NAMES)}
X_POWER, X_DE, X_DA, X_DR, X_LEF, X_LEF_FILT = 13, 14, 15, 16, 17, 18
U_THROTTLE, U_DE, U_DA, U_DR = 0, 1, 2, 3


@njit(cache=True)
def state_from_flight(xf):
    """Plant state x (19) from flight coordinates xf (18)."""
    x = np.empty(N_STATE)
    vt, alpha, beta = xf[0], xf[1], xf[2]
    cb = math.cos(beta)
    x[0], x[1], x[2] = xf[9], xf[10], -xf[11]
    x[3], x[4], x[5] = vt * math.cos(alpha) * cb, vt * math.sin(beta), vt * math.sin(alpha) * cb
    x[6:10] = quat_from_euler(xf[3], xf[4], xf[5])
    x[10:13] = xf[6:9]
    x[13:19] = xf[12:18]
    return x


@njit(cache=True)
def flight_from_state(x):
    """Flight coordinates xf (18) from the plant state x (19)."""
    xf = np.empty(N_FLIGHT)
    vt, alpha, beta = wind_angles(x[3:6])
    phi, theta, psi = euler_from_quat(x[6:10] / math.sqrt(np.sum(x[6:10] ** 2)))
    xf[0], xf[1], xf[2], xf[3], xf[4], xf[5] = vt, alpha, beta, phi, theta, psi
    xf[6:9] = x[10:13]
    xf[9], xf[10], xf[11] = x[0], x[1], -x[2]
    xf[12:18] = x[13:19]
    return xf


@njit(cache=True)
def flight_derivative(x, xdot):
    """Time derivative of the flight coordinates from x and its derivative xdot (S&L eq. 2.3-10,
    Euler kinematics eq. 1.4-4): V_dot, alpha_dot, beta_dot, phi/theta/psi_dot, ..."""
    u, v, w = x[3], x[4], x[5]
    ud, vd, wd = xdot[3], xdot[4], xdot[5]
    vt, _, beta = wind_angles(x[3:6])
    phi, theta, _ = euler_from_quat(x[6:10] / math.sqrt(np.sum(x[6:10] ** 2)))
    p, q, r = x[10], x[11], x[12]
    out = np.empty(N_FLIGHT)
    vtd = (u * ud + v * vd + w * wd) / vt
    out[0] = vtd
    out[1] = (u * wd - w * ud) / (u * u + w * w)
    out[2] = (vt * vd - v * vtd) / (vt * vt * math.cos(beta))
    sf, cf = math.sin(phi), math.cos(phi)
    out[3] = p + math.tan(theta) * (q * sf + r * cf)
    out[4] = q * cf - r * sf
    out[5] = (q * sf + r * cf) / math.cos(theta)
    out[6:9] = xdot[10:13]
    out[9], out[10], out[11] = xdot[0], xdot[1], -xdot[2]
    out[12:18] = xdot[13:19]
    return out
