"""Kinematic angle-of-attack rate from IMU, attitude and airspeed (design-reference.md sec. 6.1).

With u = V cos(alpha) cos(beta), w = V sin(alpha) cos(beta) and the body force equations
u' = a_x - g sin(theta) + r v - q w, w' = a_z + g cos(phi) cos(theta) + q u - p v
(a = specific force at the CG, body axes), alpha' = (u w' - w u') / (u^2 + w^2):

    alpha' = q - tan(beta) (p cos(alpha) + r sin(alpha))
             + [cos(alpha) (a_z + g cos(phi) cos(theta)) - sin(alpha) (a_x - g sin(theta))] / (V cos(beta))

The accelerometer sits at r_acc from the CG: a_cg = a_acc - (omega_dot x r + omega x (omega x r)).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _cross(a, b) -> np.ndarray:
    """a x b of two 3-vectors, in numpy.cross's order of operations (bit for bit the same),
    without its general-case overhead (about 40 us a call here, 3 calls a frame). The three
    functions here are compiled: the Python estimator and the compiled closed loop share them."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@njit(cache=True)
def cg_specific_force(f_acc: np.ndarray, omega: np.ndarray, omega_dot: np.ndarray,
                      r_acc_m: np.ndarray) -> np.ndarray:
    """Specific force at the CG (m/s^2, body axes) from the accelerometer's at ``r_acc_m``."""
    return f_acc - (_cross(omega_dot, r_acc_m) + _cross(omega, _cross(omega, r_acc_m)))


@njit(cache=True)
def alpha_rate(alpha: float, beta: float, p: float, q: float, r: float, ax: float, az: float,
               theta: float, phi: float, vt: float, g: float) -> float:
    """alpha' (rad/s) of the module docstring; a_x, a_z specific force at the CG (m/s^2)."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    return (q - math.tan(beta) * (p * ca + r * sa)
            + (ca * (az + g * math.cos(phi) * math.cos(theta)) - sa * (ax - g * math.sin(theta)))
            / (vt * math.cos(beta)))
