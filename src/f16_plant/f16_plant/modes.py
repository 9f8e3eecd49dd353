"""Modal analysis of the longitudinal and lateral-directional models.

Longitudinal (V, alpha, q, theta): the two eigenvalue pairs of largest and smallest modulus
are the short period and the phugoid. Lateral (beta, p, r, phi): the complex pair is the Dutch
roll; of the two real roots the faster is the roll subsidence, the slower the spiral.
A pair of real roots is described by its equivalent second-order polynomial
s^2 - (l1 + l2) s + l1 l2: wn = sqrt(l1 l2), zeta = -(l1 + l2) / (2 wn) (> 1), and by the
time constants -1/l; if l1 l2 < 0 the pair is divergent (wn, zeta NaN).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:                  # python-control only in the annotations: f16-linearize --help stays light
    import control as ct


@dataclass(frozen=True)
class Mode:
    """One mode: eigenvalues (1/s), natural frequency (rad/s), damping ratio, time constants
    (s, of real roots; negative means divergent), period (s, oscillatory modes)."""

    name: str
    eigenvalues: tuple[complex, ...]
    wn_rad_s: float
    zeta: float
    time_constants_s: tuple[float, ...]
    period_s: float

    def __str__(self) -> str:
        ev = ", ".join(f"{e.real:+.5f}{e.imag:+.5f}j" for e in self.eigenvalues)
        tc = ", ".join(f"{t:.3f}" for t in self.time_constants_s)
        return (f"{self.name:13s} eig [{ev}]  wn {self.wn_rad_s:.4f} rad/s  zeta {self.zeta:.4f}"
                + (f"  period {self.period_s:.2f} s" if math.isfinite(self.period_s) else "")
                + (f"  tau [{tc}] s" if tc else ""))


def _single(name: str, lam: complex) -> Mode:
    return Mode(name, (complex(lam),), abs(lam.real), 1.0 if lam.real < 0 else -1.0,
                (-1.0 / lam.real if lam.real != 0 else math.inf,), math.nan)


def _pair(name: str, l1: complex, l2: complex) -> Mode:
    if abs(l1.imag) > 1e-12:
        wn = abs(l1)
        return Mode(name, (complex(l1), complex(l2)), wn, -l1.real / wn, (),
                    2 * math.pi / abs(l1.imag))
    r1, r2 = l1.real, l2.real
    tcs = tuple(-1.0 / r if r != 0 else math.inf for r in (r1, r2))
    if r1 * r2 > 0:
        wn = math.sqrt(r1 * r2)
        return Mode(name, (complex(l1), complex(l2)), wn, -(r1 + r2) / (2 * wn), tcs, math.nan)
    return Mode(name, (complex(l1), complex(l2)), math.nan, math.nan, tcs, math.nan)


def _eig(sys: ct.StateSpace, n: int) -> np.ndarray:
    ev = np.linalg.eigvals(np.asarray(sys.A)[:n, :n])
    return ev[np.argsort(np.abs(ev))]


def longitudinal_modes(long_sys: ct.StateSpace) -> dict[str, Mode]:
    """Short period and phugoid of a (V, alpha, q, theta, ...) model (first 4 states)."""
    ev = _eig(long_sys, 4)
    ph = sorted(ev[:2], key=lambda e: e.imag)
    sp = sorted(ev[2:], key=lambda e: e.imag)
    return {"short_period": _pair("short period", sp[1], sp[0]),
            "phugoid": _pair("phugoid", ph[1], ph[0])}


def lateral_modes(lat_sys: ct.StateSpace) -> dict[str, Mode]:
    """Dutch roll, roll subsidence and spiral of a (beta, p, r, phi, ...) model (first 4)."""
    ev = _eig(lat_sys, 4)
    cplx = [e for e in ev if abs(e.imag) > 1e-9]
    real = sorted([e for e in ev if abs(e.imag) <= 1e-9], key=lambda e: abs(e.real))
    out = {}
    if len(cplx) == 2:
        dr = sorted(cplx, key=lambda e: e.imag)
        out["dutch_roll"] = _pair("Dutch roll", dr[1], dr[0])
        out["spiral"] = _single("spiral", real[0])
        out["roll"] = _single("roll", real[1])
    else:  # unusual: roll-spiral coupled pair or all real; report in order of modulus
        for k, e in enumerate(ev):
            out[f"lateral_{k}"] = _single(f"lateral {k}", e)
    return out
