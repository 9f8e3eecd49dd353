"""Rigid-body equations of motion over a flat, non-rotating earth (body axes, FRD / NED).

Newton-Euler about the CG (Stevens, Lewis & Johnson 3rd ed., Table 2.5-1, flat earth): with F_b (aero +
thrust, without gravity), moment M_b and engine angular momentum h_eng along x_b:

    v_dot_b     = F_b / m + g_b - omega_b x v_b,            g_b = dcm_b_from_ned (0, 0, g)
    omega_dot_b = I^-1 (M_b - omega_b x (I omega_b + h_eng))
    q_dot       = 0.5 Omega(omega_b) q,                     p_dot_ned = dcm_b_from_ned^T v_b

The 13 rigid-body states are position NED (m), body velocity (m/s), quaternion, body rates
(rad/s), in that order (``f16_plant.state``).
"""

import numpy as np
from numba import njit

from f16_plant.frames import dcm_b_from_ned, quat_derivative
from f16_plant.params import P_HENG, P_IXX, P_IXZ, P_IYY, P_IZZ, P_MASS_KG

N_RIGID_BODY = 13


@njit(cache=True)
def rigid_body_derivative(x, force_b_n, moment_b_nm, g_mps2, prm):
    """Derivative of the first 13 states; returns (xdot[13], omega_dot_b[3] in rad/s^2)."""
    v = x[3:6]
    q = x[6:10]
    w = x[10:13]
    dcm = dcm_b_from_ned(q)
    m = prm[P_MASS_KG]
    ixx, iyy, izz, ixz = prm[P_IXX], prm[P_IYY], prm[P_IZZ], prm[P_IXZ]
    out = np.empty(N_RIGID_BODY)
    out[0:3] = dcm.T @ v
    g_b = dcm[:, 2] * g_mps2
    out[3] = force_b_n[0] / m + g_b[0] - (w[1] * v[2] - w[2] * v[1])
    out[4] = force_b_n[1] / m + g_b[1] - (w[2] * v[0] - w[0] * v[2])
    out[5] = force_b_n[2] / m + g_b[2] - (w[0] * v[1] - w[1] * v[0])
    out[6:10] = quat_derivative(q, w)
    # angular momentum h = I omega + h_eng, I = [[Ixx,0,-Ixz],[0,Iyy,0],[-Ixz,0,Izz]]
    hx = ixx * w[0] - ixz * w[2] + prm[P_HENG]
    hy = iyy * w[1]
    hz = izz * w[2] - ixz * w[0]
    rx = moment_b_nm[0] - (w[1] * hz - w[2] * hy)
    ry = moment_b_nm[1] - (w[2] * hx - w[0] * hz)
    rz = moment_b_nm[2] - (w[0] * hy - w[1] * hx)
    det = ixx * izz - ixz * ixz
    wdot = np.array([(izz * rx + ixz * rz) / det, ry / iyy, (ixz * rx + ixx * rz) / det])
    out[10:13] = wdot
    return out, wdot
