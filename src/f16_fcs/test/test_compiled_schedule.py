"""The compiled rescheduling arithmetic (``f16_fcs.compiled_schedule``, which ``GainSchedule.at``,
``realise_matrices`` and ``target_filter_tf`` call and the compiled loop flies) against
independent references: the target filter's hand-written product equals ``np.polymul`` to the
bit, and the interpolation holds the edge value outside the grid. ``test_law`` compares the
realisation with scipy.signal.tf2ss and ``test_schedule`` the interpolation with scipy's
RegularGridInterpolator."""

import numpy as np
from f16_fcs.schedule import VARIABLES, load_schedule

from f16_fcs import compiled_schedule as cs


def test_target_filter_coefficients_equal_numpy_polymul_bit_for_bit():
    rng = np.random.default_rng(4)
    for _ in range(500):
        w, z, tau = rng.uniform(0.5, 10.0), rng.uniform(0.3, 1.2), rng.uniform(0.02, 0.2)
        num, den = cs.target_filter(w, z, tau)
        h = 2.0 / tau
        assert np.array_equal(num[0], w * w * np.array([-1.0, h]))
        assert np.array_equal(den, np.polymul([1.0, 2 * z * w, w * w], [1.0, h]))


def test_interpolation_outside_the_grid_is_the_edge_value():
    gs = load_schedule()
    bp = [np.asarray(gs.breakpoints[n], dtype=float) for n, _ in VARIABLES]
    inside = [b[0] for b in bp]
    for k in range(4):                                   # each variable past either end
        for edge, past in ((bp[k][0], bp[k][0] - 0.3 * abs(bp[k][0])), (bp[k][-1], bp[k][-1] * 1.3)):
            at_edge, beyond = list(inside), list(inside)
            at_edge[k], beyond[k] = edge, past
            a, b = gs.at(*at_edge), gs.at(*beyond)
            assert all(np.array_equal(a[n], b[n]) for n in a)
