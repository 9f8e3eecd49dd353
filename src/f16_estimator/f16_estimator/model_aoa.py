"""Model-based angle of attack: invert the aerodynamic Z force (design-reference.md sec. 6.2).

Thrust acts along body x in the TP-1538 / Stevens-Lewis model, so the body-z specific force at
the CG is aerodynamic only: m a_z = qbar S C_Z(alpha, beta, elevator, LEF, q c/2V). The model
C_Z is the plant's own database scaled by ``cz_scale`` (1.05 in the evaluation: the estimator must
not know the truth). The root is found with ``scipy.optimize.brentq`` in a bracket of +-4 deg
around the previous estimate; with no sign change there, the +-10..+45 deg range is scanned every
2 deg and the root nearest the previous estimate is taken (several roots beyond stall); with no
root at all the last valid value is kept and ``ok`` is False.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.optimize
from f16_plant.aero import coefficients
from f16_plant.params import AircraftParams

RAD = math.pi / 180.0
SCAN_DEG = np.arange(-10.0, 45.0 + 1e-9, 2.0)


class ModelAoa:
    def __init__(self, params: AircraftParams, cz_scale: float = 1.0):
        if not (math.isfinite(cz_scale) and cz_scale > 0):
            raise ValueError(f"cz_scale must be positive, got {cz_scale!r}")
        self.prm = params.packed
        self.mass, self.s = params.mass_kg, params.wing_area_m2
        self.cz_scale = cz_scale
        self.last = math.nan

    def _residual(self, alpha_deg, beta_deg, de_deg, lef_deg, q, vt, target):
        cz = coefficients(alpha_deg, beta_deg, de_deg, 0.0, 0.0, lef_deg, 0.0, q, 0.0, vt, self.prm)[2]
        return self.cz_scale * cz - target

    def solve(self, az_cg: float, qbar: float, vt: float, beta: float, elevator: float, lef: float,
              q: float, guess: float) -> tuple[float, bool]:
        """(alpha rad, ok) from the CG specific force a_z (m/s^2), qbar (Pa), airspeed (m/s), and
        sideslip, elevator, LEF (rad), pitch rate (rad/s); ``guess`` the previous estimate (rad)."""
        vals = (az_cg, qbar, vt, beta, elevator, lef, q, guess)
        if not all(math.isfinite(v) for v in vals[:7]) or qbar <= 1.0 or vt <= 1.0:
            return self.last, False
        target = self.mass * az_cg / (qbar * self.s)            # the C_Z the force needs
        args = (beta / RAD, elevator / RAD, lef / RAD, q, vt, target)
        g0 = guess / RAD if math.isfinite(guess) else 5.0
        lo, hi = max(g0 - 4.0, -10.0), min(g0 + 4.0, 45.0)
        f = self._residual
        try:
            if f(lo, *args) * f(hi, *args) < 0:
                a = scipy.optimize.brentq(f, lo, hi, args=args, xtol=1e-6)
            else:
                v = np.array([f(x, *args) for x in SCAN_DEG])
                k = np.nonzero(v[:-1] * v[1:] <= 0)[0]
                if not len(k):
                    return self.last, False
                roots = {round(scipy.optimize.brentq(f, SCAN_DEG[i], SCAN_DEG[i + 1], args=args,
                                                     xtol=1e-6), 9) for i in k}
                a = min(roots, key=lambda x: abs(x - g0))
        except ValueError:
            return self.last, False
        self.last = a * RAD
        return self.last, True
