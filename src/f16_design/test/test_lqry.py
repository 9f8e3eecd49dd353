"""LQRy reduction against a direct Riccati solution and the closed-loop cost."""

import numpy as np
import pytest
from f16_design.lqry import lqry
from scipy.linalg import solve_continuous_are, solve_continuous_lyapunov

from f16_plant import linearize, nominal, trim


@pytest.fixture(scope="module")
def f16_long():
    """F-16 short-period/phugoid model at 15 000 ft / 500 ft/s with Nz (which has elevator
    feed-through, so Dz != 0) in the criterion."""
    p = nominal()
    sys = linearize(trim(p, altitude_m=4572.0, airspeed_mps=152.4), p).longitudinal()
    return np.asarray(sys.A), np.asarray(sys.B)[:, :1], np.asarray(sys.C), np.asarray(sys.D)[:, :1]


def test_equals_direct_riccati_with_cross_term(f16_long):
    a, b, c, d = f16_long
    cz, dz = c[:3], d[:3]  # nz, alpha, q
    q = np.diag([4.0, 10.0, 2.0])
    r = np.array([[1.0]])
    n = np.array([[0.1], [0.0], [-0.05]])
    res = lqry(a, b, cz, dz, q, r, n)
    # direct: scipy's CARE with the cross term s = Cz'QDz + Cz'N, r = R + Dz'QDz + Dz'N + N'Dz
    s_bar = cz.T @ q @ dz + cz.T @ n
    r_bar = r + dz.T @ q @ dz + dz.T @ n + n.T @ dz
    x = solve_continuous_are(a, b, cz.T @ q @ cz, r_bar, s=s_bar)
    k_direct = np.linalg.solve(r_bar, b.T @ x + s_bar.T)
    np.testing.assert_allclose(res.s, x, rtol=1e-8, atol=1e-10 * np.abs(x).max())
    np.testing.assert_allclose(res.k, k_direct, rtol=1e-8)
    assert np.all(res.e.real < 0)


def test_cost_of_the_closed_loop_is_x0_s_x0(f16_long):
    """J(x0) = x0' S x0: the Lyapunov integral of z'Qz + u'Ru + 2z'Nu along u = -Kx."""
    a, b, c, d = f16_long
    cz, dz = c[:3], d[:3]
    q, r = np.diag([4.0, 10.0, 2.0]), np.array([[1.0]])
    res = lqry(a, b, cz, dz, q, r)
    acl = a - b @ res.k
    zc = cz - dz @ res.k  # z along the closed loop
    weight = zc.T @ q @ zc + res.k.T @ r @ res.k
    p = solve_continuous_lyapunov(acl.T, -weight)
    np.testing.assert_allclose(p, res.s, rtol=1e-6, atol=1e-9 * np.abs(p).max())


def test_shape_and_value_errors():
    a, b = np.eye(2) * -1, np.ones((2, 1))
    with pytest.raises(ValueError, match=r"Cz: expected shape \(1, 2\)"):
        lqry(a, b, np.ones((1, 3)), np.zeros((1, 1)), np.eye(1), np.eye(1))
    with pytest.raises(ValueError, match="Q must be symmetric"):
        lqry(a, b, np.eye(2), np.zeros((2, 1)), np.array([[1.0, 2.0], [0.0, 1.0]]), np.eye(1))
    with pytest.raises(ValueError, match="NaN"):
        lqry(a, b, np.eye(2), np.zeros((2, 1)), np.eye(2), np.array([[np.nan]]))
