"""The law's rescheduling compiled: the interpolated point fields, the controllable-canonical
realisations, the target filter and the zero-order-hold discretisation, as the flight computer
redoes them every ``reschedule_s`` (issue 14, item 5: in Python they cost about 300 us, 150
times in a 30-s flight).

``interpolate``, ``realise`` and ``target_filter`` are the arithmetic of ``GainSchedule.at``,
``law_linear.realise_matrices`` and ``law_linear.target_filter_tf``, which call them, so the
Python law and the compiled loop share one implementation. The discretisation is
``f16_fcs.compiled_discrete`` in the compiled loop: scipy.linalg.expm's and numpy.linalg.solve's
steps on their own BLAS / LAPACK, so the bits are those of ``f16_fcs.discrete.zoh`` /
``steady_state`` that the Python law calls. A different algorithm does not do: a compiled Pade
exponential (Higham 2005) was measured to move the flights by up to 1e-8 m/s of airspeed over 120 s
(rounding in 600 re-discretisations, carried by the slow modes), above the 1e-12 issue 14 allows.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def interpolate(table, axes, axis_len, x, out):
    """``GainSchedule.at``'s multilinear interpolation into ``out`` (the flat point-field vector):
    ``table`` (n0, n1, n2, n3, F), ``axes`` the breakpoints end to end, ``axis_len`` their lengths,
    x the four scheduling variables (edge held outside the grid)."""
    lo_idx = np.zeros(4, dtype=np.int64)
    wts = np.zeros(4)
    start = 0
    for k in range(4):
        n = axis_len[k]
        ax = axes[start:start + n]
        start += n
        if n == 1:
            continue
        v = min(max(x[k], ax[0]), ax[n - 1])
        i = min(int(np.searchsorted(ax, v, side="right")) - 1, n - 2)
        lo_idx[k] = i
        wts[k] = (v - ax[i]) / (ax[i + 1] - ax[i])
    out[:] = 0.0
    for corner in range(16):
        w = 1.0
        sel = np.zeros(4, dtype=np.int64)
        for d in range(4):
            hi = corner >> d & 1
            w *= wts[d] if hi else 1.0 - wts[d]
            sel[d] = lo_idx[d] + hi if axis_len[d] > 1 else 0
        if w != 0.0:
            row = table[sel[0], sel[1], sel[2], sel[3]]
            for f in range(out.shape[0]):
                out[f] += w * row[f]


@njit(cache=True)
def realise(num, den):
    """The arithmetic of ``law_linear.realise_matrices`` (which checks and trims its input and
    calls this) for a proper num (rows, <= n + 1 columns) and den (n + 1, n >= 1)."""
    den = den / den[0]
    n = den.shape[0] - 1
    rows, cols = num.shape
    full = np.zeros((rows, n + 1))
    full[:, n + 1 - cols:] = num
    full = full / 1.0
    a = np.zeros((n, n))
    a[0] = -den[1:]
    for i in range(1, n):
        a[i, i - 1] = 1.0
    b = np.zeros((n, 1))
    b[0, 0] = 1.0
    d = full[:, :1].copy()
    c = full[:, 1:] - d * den[1:]
    return a, b, np.ascontiguousarray(c), np.ascontiguousarray(d)


@njit(cache=True)
def target_filter(w, z, tau):
    """(num (1, 2), den (4,)) of P(s) M(s) = w^2 (h - s) / ((s^2 + 2 z w s + w^2)(s + h)), h = 2 / tau
    (the first-order Pade of the delay): ``law_linear.target_filter_tf``'s numbers."""
    h = 2.0 / tau
    num = np.array([[w * w * -1.0, w * w * h]])
    a0, a1, a2 = 1.0, 2 * z * w, w * w
    den = np.array([a0 * 1.0, a0 * h + a1 * 1.0, a1 * h + a2 * 1.0, a2 * h])
    return num, den
