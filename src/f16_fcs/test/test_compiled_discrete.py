"""The compiled re-discretisation (``f16_fcs.compiled_discrete``, which the compiled loop's
reschedule flies) against the functions it stands in for: scipy.linalg.expm and numpy.linalg.solve
through ``f16_fcs.discrete``. The claim is bit-identity, so every comparison is ``np.array_equal``."""

import numpy as np
import scipy.linalg
from f16_fcs.discrete import steady_state, zoh

from f16_fcs import compiled_discrete as cd


def test_numpys_lapack_is_found_and_the_start_up_self_check_passes():
    """Pip wheels (this project's install) carry NumPy's OpenBLAS; without it the loop would fall
    back to object mode (slower, same bits)."""
    assert cd.AVAILABLE
    assert cd.self_check()


def test_the_exponential_equals_scipys_bit_for_bit_over_every_pade_order():
    rng = np.random.default_rng(7)
    orders, handled = set(), 0
    for k in range(3000):
        n = int(rng.integers(2, 12))
        a = rng.normal(size=(n, n)) * 10 ** rng.uniform(-4.0, 0.6) / n
        shape = k % 4
        if shape == 1:
            a = np.triu(a)
        elif shape == 2:
            a = np.tril(a)
        elif shape == 3:
            a[-1, :] = 0.0                               # a zero-order-hold block [[A dt, B dt], [0, 0]]
        am = np.empty((5, n, n))
        am[0] = a
        orders.add(cd._order(am, n, np.array([n, 1, n * n, 0], np.int32)))
        ok, e = cd.expm(a)
        if ok:
            handled += 1
            assert np.array_equal(e, scipy.linalg.expm(a)), (n, k)
    assert {3, 5, 7, 9, 13} <= orders
    assert handled >= 2900                               # only scaled cases (s > 0) go to SciPy


def test_strongly_non_normal_matrices_equal_scipys_or_are_handed_back():
    """Where |A|'s powers outgrow A's (large off-diagonal terms), SciPy scales further even at
    order 13 (Al-Mohy & Higham's extra scaling): those must go back to SciPy, the rest match."""
    rng = np.random.default_rng(3)
    handed_back = 0
    for k in range(1500):
        n = int(rng.integers(2, 7))
        a = rng.normal(size=(n, n))
        if k % 2 == 0:
            a = np.triu(a) * 10 ** rng.uniform(0.0, 2.0)
            np.fill_diagonal(a, rng.normal(size=n) * 0.5)
        a *= rng.uniform(0.3, 3.0)
        ok, e = cd.expm(a)
        handed_back += not ok
        if ok:
            assert np.array_equal(e, scipy.linalg.expm(a)), k
    assert handed_back > 0


def test_scaled_diagonal_and_scalar_cases_are_handed_back_to_scipy():
    assert not cd.expm(np.array([[0.0, 50.0], [-50.0, 0.0]]))[0]     # needs scaling and squaring
    assert not cd.expm(np.diag([1.0, 2.0]))[0]
    assert not cd.expm(np.array([[0.5]]))[0]


def test_zero_order_hold_and_equilibrium_equal_the_python_laws_bit_for_bit():
    """The shapes the law reschedules (1-8 states, one input, 10 ms) and their equilibria, where
    SciPy's own LAPACK would round differently in about 0.2 % of the solves."""
    rng = np.random.default_rng(11)
    for _ in range(3000):
        n = int(rng.integers(1, 9))
        a = rng.normal(size=(n, n)) * 0.3 - np.eye(n) * rng.uniform(0.1, 30.0)
        b, u = rng.normal(size=(n, 1)), rng.normal(size=1)
        ok, phi, gam = cd.zoh(a, b, 0.01)
        ref_phi, ref_gam = zoh(a, b, 0.01)
        assert ok and np.array_equal(phi, ref_phi) and np.array_equal(gam, ref_gam)
        ok, x = cd.steady_state(phi, gam, u)
        assert ok and np.array_equal(x, steady_state(phi, gam, u))
