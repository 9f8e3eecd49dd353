"""LQRy: output-weighted LQ regulator, reduced to python-control's ``lqr`` with a cross term.

Cost (MATLAB ``lqry`` convention): J = integral (z'Qz + u'Ru + 2 z'N u) dt with z = Cz x + Dz u.
Substituting z gives an LQR problem in x and u (design-reference.md sec. 2.5):

    Qbar = Cz' Q Cz,   Nbar = Cz' Q Dz + Cz' N,   Rbar = R + Dz' Q Dz + Dz' N + N' Dz

solved by ``control.lqr(A, B, Qbar, Rbar, Nbar)``; the optimal law is u = -K x.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np


@dataclass(frozen=True)
class LqryResult:
    """Gain K (m x n, u = -K x), Riccati solution S (n x n), closed-loop eigenvalues E (1/s),
    and the reduced weights (Qbar, Rbar, Nbar) that were passed to ``control.lqr``."""

    k: np.ndarray
    s: np.ndarray
    e: np.ndarray
    q_bar: np.ndarray
    r_bar: np.ndarray
    n_bar: np.ndarray


def _matrix(name: str, m, shape: tuple[int, int]) -> np.ndarray:
    a = np.atleast_2d(np.asarray(m, dtype=float))
    if a.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, found {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: contains NaN or Inf")
    return a


def lqry(a, b, cz, dz, q, r, n=None) -> LqryResult:
    """Solve the LQRy problem of the module docstring.

    Parameters
    ----------
    a, b : (n, n), (n, m) synthesis-model dynamics.
    cz, dz : (p, n), (p, m) criterion output z = Cz x + Dz u.
    q : (p, p) symmetric weight on z;  r : (m, m) symmetric positive-definite weight on u.
    n : (p, m) cross weight, default zero.
    """
    a = np.atleast_2d(np.asarray(a, dtype=float))
    nx = a.shape[0]
    a = _matrix("A", a, (nx, nx))
    nu = np.atleast_2d(np.asarray(b, dtype=float)).shape[1]
    b = _matrix("B", b, (nx, nu))
    nz = np.atleast_2d(np.asarray(cz, dtype=float)).shape[0]
    cz = _matrix("Cz", cz, (nz, nx))
    dz = _matrix("Dz", dz, (nz, nu))
    q = _matrix("Q", q, (nz, nz))
    r = _matrix("R", r, (nu, nu))
    n = np.zeros((nz, nu)) if n is None else _matrix("N", n, (nz, nu))
    for name, w in (("Q", q), ("R", r)):
        if not np.allclose(w, w.T, rtol=1e-12, atol=1e-14 * max(1.0, np.abs(w).max())):
            raise ValueError(f"{name} must be symmetric")
    q_bar = cz.T @ q @ cz
    n_bar = cz.T @ q @ dz + cz.T @ n
    r_bar = r + dz.T @ q @ dz + dz.T @ n + n.T @ dz
    q_bar = 0.5 * (q_bar + q_bar.T)  # python-control's CARE check wants exact symmetry
    r_bar = 0.5 * (r_bar + r_bar.T)
    if np.min(np.linalg.eigvalsh(r_bar)) <= 0:
        raise ValueError("Rbar = R + Dz'QDz + Dz'N + N'Dz must be positive definite")
    k, s, e = ct.lqr(a, b, q_bar, r_bar, n_bar)
    return LqryResult(np.asarray(k), np.asarray(s), np.asarray(e), q_bar, r_bar, n_bar)
