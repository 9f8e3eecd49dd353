"""The law's re-discretisation compiled, to the bit: ``f16_fcs.discrete.zoh`` (scipy.linalg.expm)
and ``steady_state`` (numpy.linalg.solve) for the compiled loop's reschedule.

SciPy's exponential (Al-Mohy & Higham 2009, "A new scaling and squaring algorithm for the matrix
exponential", SIAM J. Matrix Anal. Appl. 31(3)) picks a Pade order m from exact 1-norms of A's
powers and |A|^k spins, forms U and V, and solves (V - U) X = V + U with LAPACK. This module takes
the same steps in numba and calls the same BLAS / LAPACK routines (``scipy.linalg.cython_blas`` /
``cython_lapack``, the library SciPy's own C kernel links), with the same arguments and the same
element-wise operation order, so the result has the same bits for every case it handles: the
unscaled orders m = 3, 5, 7, 9, 13 (s = 0) of a dense or triangular n x n matrix, n < 400.
Anything else (scaling needed, a diagonal or 1 x 1 matrix, a LAPACK failure) reports ``ok =
False`` and the caller uses SciPy. ``self_check`` compares against the installed SciPy on fixed
matrices, so a SciPy whose algorithm changed is detected at start-up rather than flown.

``solve`` is numpy.linalg.solve for one right-hand side: it calls the ``dgesv`` of NumPy's own
LAPACK (``numpy.libs``, 64-bit integers) on the same column-major copy; SciPy's LAPACK (another
OpenBLAS release) rounds differently in about 0.2 % of 1-7 state solves. Where NumPy's library
cannot be found (not a pip wheel), ``AVAILABLE`` is False and the loop stays on the object-mode
path.

Why: one re-discretisation (three exponentials, two solves) cost about 70 us through Python
objects, a third of the compiled loop's time (issue 14, item 5).
"""

from __future__ import annotations

import ctypes
import glob
import math
import os

import llvmlite.binding as llvm
import numpy as np
import scipy.linalg
from numba import njit, types
from numba.core import cgutils
from numba.extending import get_cython_function_address, intrinsic


def _external(module: str, name: str, n_args: int):
    """A LAPACK / BLAS routine of SciPy's library as a numba external function (pointer
    arguments, Fortran convention); registered by symbol name, so the callers stay cacheable."""
    symbol = f"f16_fcs_{name}"
    llvm.add_symbol(symbol, get_cython_function_address(f"scipy.linalg.{module}", name))
    return types.ExternalFunction(symbol, types.void(*[types.voidptr] * n_args))


_dgemm = _external("cython_blas", "dgemm", 13)
_dgemv = _external("cython_blas", "dgemv", 11)
_dcopy = _external("cython_blas", "dcopy", 5)
_dscal = _external("cython_blas", "dscal", 4)
_daxpy = _external("cython_blas", "daxpy", 6)
_dgetrf = _external("cython_lapack", "dgetrf", 6)
_dgetrs = _external("cython_lapack", "dgetrs", 9)


def _numpy_dgesv() -> int:
    """Address of the dgesv that numpy.linalg.solve calls (its wheel's OpenBLAS), or 0."""
    libs = glob.glob(os.path.join(os.path.dirname(np.__file__), os.pardir, "numpy.libs",
                                  "libscipy_openblas64_*.so"))
    try:
        return ctypes.cast(ctypes.CDLL(libs[0])["scipy_dgesv_64_"], ctypes.c_void_p).value if libs else 0
    except (OSError, AttributeError):
        return 0


_NUMPY_DGESV = _numpy_dgesv()
# never called when NumPy's is missing (AVAILABLE False); the symbol must still resolve
llvm.add_symbol("f16_fcs_numpy_dgesv", _NUMPY_DGESV or get_cython_function_address(
    "scipy.linalg.cython_lapack", "dgesv"))
_dgesv64 = types.ExternalFunction("f16_fcs_numpy_dgesv", types.void(*[types.voidptr] * 8))


@intrinsic
def _at(typingctx, arr, k):
    """Pointer to element k of a C-contiguous array (its flat index)."""
    def codegen(context, builder, sig, args):
        ary = context.make_array(sig.args[0])(context, builder, args[0])
        return builder.bitcast(builder.gep(ary.data, [args[1]]), cgutils.voidptr_t)
    return types.voidptr(arr, k), codegen


# Al-Mohy & Higham's theta_m (m = 3, 5, 7, 9, 13) and the backward-error bound coefficients,
# as SciPy's kernel holds them
_THETA = np.array([1.495585217958292e-002, 2.539398330063230e-001, 9.504178996162932e-001,
                   2.097847961257068e+000, 4.250000000000000e+000])
_COEFF = np.array([1.1191048088221578e-11, 1.1167770708198077e-06, 4.9826124310493469e-01,
                   6.5662862500000000e+05, 1.2573361865339437e+19])
# Pade numerator coefficients b_0..b_{m-1} (b_m = 1)
_B3 = np.array([120.0, 60.0, 12.0])
_B5 = np.array([30240.0, 15120.0, 3360.0, 420.0, 30.0])
_B7 = np.array([17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0])
_B9 = np.array([17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0, 2162160.0, 110880.0,
                3960.0, 90.0])
_B13 = np.array([64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
                 129060195264000.0, 10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0,
                 40840800.0, 960960.0, 16380.0, 182.0])
_N, _T = np.array([ord("N")], np.uint8), np.array([ord("T")], np.uint8)
_ONE_ZERO = np.array([1.0, 0.0, -1.0, 2.0])             # BLAS alpha / beta values


@njit(cache=True)
def _gemm(iv, a, b, beta, c):
    """dgemm("N", "N", n, n, n, 1, a, n, b, n, beta, c, n) on row-major n x n buffers; ``iv`` the
    int32 scalars [n, 1, n^2, info], ``beta`` a pointer."""
    n = _at(iv, 0)
    _dgemm(_at(_N, 0), _at(_N, 0), n, n, n, _at(_ONE_ZERO, 0), _at(a, 0), n, _at(b, 0), n, beta, _at(c, 0), n)


@njit(cache=True)
def _gemv(iv, a, x, y):
    """y = op(a) x by dgemv("N", n, n, 1, a, n, x, 1, 0, y, 1) on a row-major buffer."""
    n, one = _at(iv, 0), _at(iv, 1)
    _dgemv(_at(_N, 0), n, n, _at(_ONE_ZERO, 0), _at(a, 0), n, _at(x, 0), one, _at(_ONE_ZERO, 1), _at(y, 0),
           one)


@njit(cache=True)
def _norm1(a, n):
    """Exact 1-norm, summed in the kernel's order (rows top to bottom, then the largest column)."""
    work = np.empty(n)
    for j in range(n):
        work[j] = abs(a[0, j])
    for i in range(1, n):
        for j in range(n):
            work[j] += abs(a[i, j])
    t = 0.0
    for j in range(n):
        if work[j] > t:
            t = work[j]
    return t


@njit(cache=True)
def _spin(iv, n, absa, work, k):
    """k double spins of |A| on the work vector (its second half holds the result)."""
    for _ in range(k):
        _gemv(iv, absa, work[n:], work[:n])
        _gemv(iv, absa, work[:n], work[n:])
    t = 0.0
    for i in range(n):
        if work[n + i] > t:
            t = work[n + i]
    return t


@njit(cache=True)
def _extra_scaling(t, norm_a, k, degree):
    """Al-Mohy & Higham's extra scaling for the order of index k, from the spun |A|^(degree + 1)
    1-norm t (0: the order needs none)."""
    return max(int(math.ceil(math.log2(t / norm_a / _COEFF[k]) / degree)), 0)


@njit(cache=True)
def _order(am, n, iv):
    """Pade order m and scaling s for am[0] (SciPy's pick_pade_structure, n < 400), powers in
    am[1..4] (A^2, A^4, A^6, and A^8 from m = 7 on); m = -1 where SciPy would scale (s > 0)."""
    work = np.empty(2 * n)
    work[:n] = 1.0
    absa = np.abs(am[0])
    _gemv(iv, absa, work[:n], work[n:])
    norm_a = 0.0
    for i in range(n):
        if work[n + i] > norm_a:
            norm_a = work[n + i]
    _gemm(iv, am[0], am[0], _at(_ONE_ZERO, 1), am[1])
    _gemm(iv, am[1], am[1], _at(_ONE_ZERO, 1), am[2])
    _gemm(iv, am[2], am[1], _at(_ONE_ZERO, 1), am[3])
    d4 = _norm1(am[2], n) ** 0.25
    d6 = _norm1(am[3], n) ** (1.0 / 6.0)
    eta1 = max(d4, d6)
    t = _spin(iv, n, absa, work, 3)             # spun whatever the test: the spins accumulate
    if eta1 < _THETA[0] and _extra_scaling(t, norm_a, 0, 6) == 0:
        return 3
    t = _spin(iv, n, absa, work, 2)             # spun whatever the test: the spins accumulate
    if eta1 < _THETA[1] and _extra_scaling(t, norm_a, 1, 10) == 0:
        return 5
    _gemm(iv, am[2], am[2], _at(_ONE_ZERO, 1), am[4])
    d8 = _norm1(am[4], n) ** 0.125
    eta2 = max(d6, d8)
    t = _spin(iv, n, absa, work, 2)             # spun whatever the test: the spins accumulate
    if eta2 < _THETA[2] and _extra_scaling(t, norm_a, 2, 14) == 0:
        return 7
    t = _spin(iv, n, absa, work, 2)             # spun whatever the test: the spins accumulate
    if eta2 < _THETA[3] and _extra_scaling(t, norm_a, 3, 18) == 0:
        return 9
    _gemm(iv, am[3], am[2], _at(_ONE_ZERO, 1), am[4])
    d10 = _norm1(am[4], n) ** 0.1
    eta4 = min(eta2, max(d8, d10))
    s = max(int(math.ceil(math.log2(eta4 / _THETA[4]))), 0)
    if s != 0:
        return -1
    t = _spin(iv, n, absa, work, 4)
    return 13 if _extra_scaling(t, norm_a, 4, 26.0) == 0 else -1


@njit(cache=True)
def _pade(am, n, m, iv):
    """exp(A) into am[0] from the order-m Pade approximant (SciPy's pade_UV_calc); LAPACK info."""
    n2 = n * n
    flat = am.reshape(5 * n2)
    if m == 3:
        b = _B3
        _dcopy(_at(iv, 2), _at(am[0], 0), _at(iv, 1), _at(am[3], 0), _at(iv, 1))
        _gemm(iv, am[1], am[0], _at(_B3, 1), am[3])
        _dscal(_at(iv, 2), _at(_B3, 2), _at(am[1], 0), _at(iv, 1))
        for i in range(n):
            am[1, i, i] += b[0]
    elif m == 5:
        b = _B5
        for i in range(n):                              # U's factor in am[4], V in am[1]
            for j in range(n):
                am[4, i, j] = am[2, i, j] + b[3] * am[1, i, j]
                am[1, i, j] = b[4] * am[2, i, j] + b[2] * am[1, i, j]
                if i == j:
                    am[4, i, j] += b[1]
                    am[1, i, j] += b[0]
        _gemm(iv, am[4], am[0], _at(_ONE_ZERO, 1), am[3])
    elif m == 7:
        b = _B7
        for i in range(n):                              # element-wise, so one pass does both
            for j in range(n):
                am[4, i, j] = am[3, i, j] + b[5] * am[2, i, j] + b[3] * am[1, i, j]
                am[1, i, j] = b[6] * am[3, i, j] + b[4] * am[2, i, j] + b[2] * am[1, i, j]
                if i == j:
                    am[4, i, j] += b[1]
                    am[1, i, j] += b[0]
        _gemm(iv, am[4], am[0], _at(_ONE_ZERO, 1), am[3])
    elif m == 9:
        b = _B9
        for i in range(n):
            for j in range(n):
                t1, t2 = am[4, i, j], am[1, i, j]
                am[4, i, j] = t1 + b[7] * am[3, i, j] + b[5] * am[2, i, j] + b[3] * t2
                am[1, i, j] = b[8] * t1 + b[6] * am[3, i, j] + b[4] * am[2, i, j] + b[2] * t2
                if i == j:
                    am[4, i, j] += b[1]
                    am[1, i, j] += b[0]
        _gemm(iv, am[4], am[0], _at(_ONE_ZERO, 1), am[3])
    else:
        b = _B13
        work = np.empty((n, n))
        for i in range(n):
            for j in range(n):
                t1, t2, t3 = am[1, i, j], am[2, i, j], am[3, i, j]
                am[2, i, j] = b[7] * t3 + b[5] * t2 + b[3] * t1
                am[4, i, j] = b[12] * t3 + b[10] * t2 + b[8] * t1
                am[1, i, j] = b[6] * t3 + b[4] * t2 + b[2] * t1
                work[i, j] = t3 + b[11] * t2 + b[9] * t1
                if i == j:
                    am[2, i, j] += b[1]
                    am[1, i, j] += b[0]
        _gemm(iv, am[4], am[3], _at(_ONE_ZERO, 0), am[1])
        _gemm(iv, work, am[3], _at(_ONE_ZERO, 0), am[2])
        _gemm(iv, am[2], am[0], _at(_ONE_ZERO, 0), am[3])
    _daxpy(_at(iv, 2), _at(_ONE_ZERO, 2), _at(am[3], 0), _at(iv, 1), _at(am[1], 0), _at(iv, 1))
    for j in range(n):                                  # U transposed into am[2] (column-major)
        for i in range(n):
            flat[2 * n2 + i * n + j] = flat[3 * n2 + j * n + i]
    ipiv = np.empty(n, np.int32)
    _dgetrf(_at(iv, 0), _at(iv, 0), _at(am[1], 0), _at(iv, 0), _at(ipiv, 0), _at(iv, 3))
    if iv[3] != 0:
        return int(iv[3])
    _dgetrs(_at(_T, 0), _at(iv, 0), _at(iv, 0), _at(am[1], 0), _at(iv, 0), _at(ipiv, 0), _at(am[2], 0),
            _at(iv, 0), _at(iv, 3))
    _dscal(_at(iv, 2), _at(_ONE_ZERO, 3), _at(am[2], 0), _at(iv, 1))
    for i in range(n):
        am[2, i, i] += 1.0
    for j in range(n):                                  # back to row-major into am[0]
        for i in range(n):
            flat[i * n + j] = flat[2 * n2 + j * n + i]
    return int(iv[3])


@njit(cache=True)
def expm(a):
    """(ok, exp(a)) with scipy.linalg.expm's bits when ok; ok False: use SciPy (see the module)."""
    n = a.shape[0]
    lower, upper = 0, 0
    for i in range(n):
        for j in range(n):
            if a[i, j] != 0.0:
                lower, upper = max(lower, i - j), max(upper, j - i)
    out = np.empty((n, n))
    if n < 2 or n >= 400 or (lower == 0 and upper == 0):
        return False, out
    am = np.empty((5, n, n))
    am[0] = a
    iv = np.array([n, 1, n * n, 0], np.int32)
    m = _order(am, n, iv)
    if m < 0 or _pade(am, n, m, iv) != 0:
        return False, out
    out[:] = am[0]
    for i in range(n):                                  # a triangular input keeps its zeros
        for j in range(n):
            if (lower == 0 and i > j) or (upper == 0 and j > i):
                out[i, j] = 0.0
    return True, out


@njit(cache=True)
def solve(a, b):
    """(ok, x) with a x = b by numpy.linalg.solve's LAPACK call and bits (a n x n, b length n)."""
    n = a.shape[0]
    af = np.empty((n, n))
    for i in range(n):                                  # column-major copy, as NumPy linearises
        for j in range(n):
            af[j, i] = a[i, j]
    x = b.copy()
    iv = np.array([n, 1, n, n, 0], np.int64)             # n, nrhs, lda, ldb, info
    ipiv = np.empty(n, np.int64)
    _dgesv64(_at(iv, 0), _at(iv, 1), _at(af, 0), _at(iv, 2), _at(ipiv, 0), _at(x, 0), _at(iv, 3), _at(iv, 4))
    return iv[4] == 0, x


@njit(cache=True)
def zoh(a, b, dt_s):
    """(ok, Phi, Gamma): ``f16_fcs.discrete.zoh`` with its bits when ok."""
    n, m = a.shape[0], b.shape[1]
    blk = np.zeros((n + m, n + m))
    blk[:n, :n] = a
    blk[:n, n:] = b
    ok, e = expm(blk * dt_s)
    return ok, np.ascontiguousarray(e[:n, :n]), np.ascontiguousarray(e[:n, n:])


@njit(cache=True)
def steady_state(phi, gamma, u):
    """(ok, x): ``f16_fcs.discrete.steady_state`` (x = Phi x + Gamma u) with its bits when ok."""
    n = phi.shape[0]
    rhs = np.empty(n)
    for i in range(n):
        rhs[i] = gamma[i, 0] * u[0]
    return solve(np.eye(n) - phi, rhs)


def self_check() -> bool:
    """Whether ``expm`` and ``steady_state`` equal scipy.linalg.expm and numpy.linalg.solve (through
    ``f16_fcs.discrete``) bit for bit on fixed matrices: every Pade order handled (3 to 13), both
    triangular shapes, the zero-order-hold blocks and their equilibria."""
    from f16_fcs.discrete import steady_state as np_steady
    from f16_fcs.discrete import zoh as np_zoh

    if not _NUMPY_DGESV:
        return False
    rng = np.random.default_rng(14)
    for n in range(1, 8):
        a = rng.normal(size=(n, n)) * 0.3 - np.eye(n) * rng.uniform(0.1, 30.0)
        b, u = rng.normal(size=(n, 1)), rng.normal(size=1)
        ok, phi, gam = zoh(a, b, 0.01)
        ok_x, x = steady_state(phi, gam, u)
        ref_phi, ref_gam = np_zoh(a, b, 0.01)
        if not (ok and ok_x and np.array_equal(phi, ref_phi) and np.array_equal(gam, ref_gam)
                and np.array_equal(x, np_steady(ref_phi, ref_gam, u))):
            return False
    for scale in (1e-3, 5e-2, 0.3, 1.0, 2.5, 4.0):
        for n in (2, 4, 8):
            a = rng.normal(size=(n, n)) * scale / n
            for mat in (a, np.triu(a), np.tril(a)):
                ok, e = expm(np.ascontiguousarray(mat))
                if ok and not np.array_equal(e, scipy.linalg.expm(mat)):
                    return False
    return True


AVAILABLE = self_check()
