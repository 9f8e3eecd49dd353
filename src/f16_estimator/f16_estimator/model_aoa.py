"""Model-based angle of attack: invert the aerodynamic Z force (design-reference.md sec. 6.2).

Thrust acts along body x in the TP-1538 / Stevens-Lewis model, so the body-z specific force at
the CG is aerodynamic only: m a_z = qbar S C_Z(alpha, beta, elevator, LEF, q c/2V). The model
C_Z is the plant's own database scaled by ``cz_scale`` (1.05 in the evaluation: the estimator must
not know the truth). The root is found with Brent's method (``brent_root``: the steps of
``scipy.optimize.brentq``, Brent 1973 as scipy orders them, so the same root to the bit; compiled,
so the Python estimator and the compiled closed loop share it) in a bracket of +-4 deg around the
previous estimate; with no sign change there, the -10..+45 deg range is scanned every 2 deg and
the root nearest the previous estimate is taken (several roots beyond stall); with no root at
all, or a NaN in the model, the last valid value is kept and ``ok`` is False.
"""

from __future__ import annotations

import math

import numpy as np
from f16_plant.aero import coefficients
from f16_plant.params import AircraftParams
from numba import njit

RAD = math.pi / 180.0
SCAN_DEG = np.arange(-10.0, 45.0 + 1e-9, 2.0)
XTOL_DEG = 1e-6
RTOL = 4 * np.finfo(float).eps       # scipy.optimize.brentq's default
MAX_ITER = 100                       # scipy.optimize.brentq's default


@njit(cache=True)
def _residual(alpha_deg, beta_deg, de_deg, lef_deg, q, vt, target, cz_scale, prm):
    cz = coefficients(alpha_deg, beta_deg, de_deg, 0.0, 0.0, lef_deg, 0.0, q, 0.0, vt, prm)[2]
    return cz_scale * cz - target


@njit(cache=True)
def brent_root(xa, xb, xtol, beta_deg, de_deg, lef_deg, q, vt, target, cz_scale, prm):
    """(root deg, status) of the C_Z residual in [xa, xb]: status 0 converged, 1 a NaN residual
    or no sign change (scipy raises ValueError), 2 not converged in ``MAX_ITER`` (RuntimeError)."""
    xpre, xcur = xa, xb
    xblk = fblk = spre = scur = 0.0
    fpre = _residual(xpre, beta_deg, de_deg, lef_deg, q, vt, target, cz_scale, prm)
    fcur = _residual(xcur, beta_deg, de_deg, lef_deg, q, vt, target, cz_scale, prm)
    if math.isnan(fpre) or math.isnan(fcur) or fpre * fcur > 0:
        return 0.0, 1
    if fpre == 0:
        return xpre, 0
    if fcur == 0:
        return xcur, 0
    for _ in range(MAX_ITER):
        if fpre != 0 and fcur != 0 and (fpre < 0) != (fcur < 0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + RTOL * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur, 0
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:                                   # secant
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:                                              # inverse quadratic
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre = scur = sbis
        else:
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = _residual(xcur, beta_deg, de_deg, lef_deg, q, vt, target, cz_scale, prm)
        if math.isnan(fcur):
            return 0.0, 1
    return xcur, 2


@njit(cache=True)
def solve_model_aoa(az_cg, qbar, vt, beta, elevator, lef, q, guess, last, mass, s, cz_scale, prm):
    """(alpha rad, ok) of ``ModelAoa.solve`` (``last``: the previous valid result, rad)."""
    finite = (math.isfinite(az_cg) and math.isfinite(qbar) and math.isfinite(vt) and math.isfinite(beta)
              and math.isfinite(elevator) and math.isfinite(lef) and math.isfinite(q))
    if not finite or qbar <= 1.0 or vt <= 1.0:
        return last, False
    target = mass * az_cg / (qbar * s)                         # the C_Z the force needs
    b, de, lf = beta / RAD, elevator / RAD, lef / RAD
    g0 = guess / RAD if math.isfinite(guess) else 5.0
    lo, hi = max(g0 - 4.0, -10.0), min(g0 + 4.0, 45.0)
    if (_residual(lo, b, de, lf, q, vt, target, cz_scale, prm)
            * _residual(hi, b, de, lf, q, vt, target, cz_scale, prm)) < 0:
        a, st = brent_root(lo, hi, XTOL_DEG, b, de, lf, q, vt, target, cz_scale, prm)
    else:
        v = np.empty(SCAN_DEG.shape[0])
        for i in range(v.shape[0]):
            v[i] = _residual(SCAN_DEG[i], b, de, lf, q, vt, target, cz_scale, prm)
        a, st, best = 0.0, -1, math.inf
        for i in range(v.shape[0] - 1):
            if v[i] * v[i + 1] <= 0:
                r, st_i = brent_root(SCAN_DEG[i], SCAN_DEG[i + 1], XTOL_DEG, b, de, lf, q, vt, target,
                                     cz_scale, prm)
                if st_i != 0:
                    st = st_i
                    break
                r = round(r, 9)                                # as the roots were de-duplicated
                if abs(r - g0) < best:
                    a, best, st = r, abs(r - g0), 0
        if st == -1:                                           # no sign change anywhere
            return last, False
    if st == 2:
        raise RuntimeError("model AoA: Brent's method did not converge in 100 iterations")
    if st == 1:
        return last, False
    return a * RAD, True


class ModelAoa:
    def __init__(self, params: AircraftParams, cz_scale: float = 1.0):
        if not (math.isfinite(cz_scale) and cz_scale > 0):
            raise ValueError(f"cz_scale must be positive, got {cz_scale!r}")
        self.prm = params.packed
        self.mass, self.s = params.mass_kg, params.wing_area_m2
        self.cz_scale = cz_scale
        self.last = math.nan

    def solve(self, az_cg: float, qbar: float, vt: float, beta: float, elevator: float, lef: float,
              q: float, guess: float) -> tuple[float, bool]:
        """(alpha rad, ok) from the CG specific force a_z (m/s^2), qbar (Pa), airspeed (m/s), and
        sideslip, elevator, LEF (rad), pitch rate (rad/s); ``guess`` the previous estimate (rad)."""
        a, ok = solve_model_aoa(float(az_cg), float(qbar), float(vt), float(beta), float(elevator),
                                float(lef), float(q), float(guess), self.last, self.mass, self.s,
                                self.cz_scale, self.prm)
        self.last = a
        return a, ok
