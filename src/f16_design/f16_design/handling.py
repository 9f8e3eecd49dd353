"""Handling-quality limits and the design targets derived from them.

MIL-F-8785C (1980), Category A, Level 1 (design-reference.md sec. 4):
short-period damping 0.35 <= zeta_sp <= 1.30 (Table IV); CAP = omega_sp^2 / (n/alpha) in
0.28..3.6 1/(g s^2) with omega_sp >= 1.0 rad/s (Fig. 1); phugoid zeta_p >= 0.04 (3.2.1.2).

n/alpha (g/rad) is the steady normal-load-factor change per unit angle of attack at constant
speed, n/alpha = V0 / (g T_theta2) with 1/T_theta2 ~= -Z_alpha / V0 = -A[alpha, alpha] of the
longitudinal model (Stevens, Lewis & Johnson 2016, sec. 4.4; thrust and gravity terms of
A[alpha, alpha] are < 1 % of it on this grid).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from f16_plant.units import G0_MPS2

ZETA_SP_MIN, ZETA_SP_MAX = 0.35, 1.30
CAP_MIN, CAP_MAX = 0.28, 3.6          # 1/(g s^2)
OMEGA_SP_MIN_RAD_S = 1.0
ZETA_PHUGOID_MIN = 0.04


def n_alpha_g_per_rad(a_long: np.ndarray, airspeed_mps: float) -> float:
    """n/alpha (g/rad) of a (V, alpha, q, theta) model: V0 * (-A[1, 1]) / g."""
    n_a = airspeed_mps * (-float(a_long[1, 1])) / G0_MPS2
    if not n_a > 0.0:
        raise ValueError(f"n/alpha = {n_a:.3g} g/rad is not positive: no lift-curve slope at this point")
    return n_a


def cap(omega_sp_rad_s: float, n_alpha: float) -> float:
    """Control anticipation parameter omega_sp^2 / (n/alpha), 1/(g s^2)."""
    return omega_sp_rad_s ** 2 / n_alpha


@dataclass(frozen=True)
class TargetZeros:
    """The three added zeros of the criterion: a complex pair at omega_rad_s with damping zeta
    (the short-period target) and a real long-period zero at -a_rad_s."""

    omega_rad_s: float
    zeta: float
    a_rad_s: float

    def polynomial(self) -> np.ndarray:
        """(s^2 + 2 zeta omega s + omega^2)(s + a), highest power first."""
        return np.polymul([1.0, 2 * self.zeta * self.omega_rad_s, self.omega_rad_s ** 2],
                          [1.0, self.a_rad_s])

    def roots(self) -> np.ndarray:
        return np.roots(self.polynomial())


def target_zeros(n_alpha: float, *, cap_target: float, zeta: float,
                 a_over_theta2: float, inv_t_theta2: float) -> TargetZeros:
    """Zeros from a CAP target: omega = sqrt(CAP * n/alpha), clipped to the Level-1 band
    [max(1.0, sqrt(0.28 n/alpha)), sqrt(3.6 n/alpha)]; the long-period zero sits at
    a = a_over_theta2 / T_theta2. Smooth in n/alpha and 1/T_theta2, hence in (qbar, Mach)."""
    for name, v in (("cap_target", cap_target), ("zeta", zeta), ("a_over_theta2", a_over_theta2)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a positive number, got {v!r}")
    lo = max(OMEGA_SP_MIN_RAD_S, math.sqrt(CAP_MIN * n_alpha))
    hi = math.sqrt(CAP_MAX * n_alpha)
    omega = min(max(math.sqrt(cap_target * n_alpha), lo), hi)
    return TargetZeros(omega, zeta, a_over_theta2 * inv_t_theta2)
