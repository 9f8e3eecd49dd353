"""The compiled rescheduling (``f16_fcs.compiled_schedule``) repeats the Python law's numbers: the
interpolation, the realisations and the target filter, to the bit."""

import numpy as np
from f16_fcs.law_linear import LawPoint, realise_matrices, target_filter_tf
from f16_fcs.schedule import VARIABLES, load_schedule

from f16_fcs import compiled_schedule as cs


def _table(gs):
    gs.at(50000.0, 0.4, 0.3, 1.0)                       # builds the flat table
    axes = [np.asarray(gs.breakpoints[n], dtype=float) for n, _ in VARIABLES]
    return (np.ascontiguousarray(gs._flat), np.concatenate(axes), np.array([len(a) for a in axes]))


def test_interpolation_realisations_and_target_filter_equal_the_python_law_bit_for_bit():
    gs = load_schedule()
    table, axes, lens = _table(gs)
    rng = np.random.default_rng(4)
    out = np.empty(table.shape[-1])
    for _ in range(200):                                # inside, on and outside the grid
        x = (rng.uniform(15000.0, 90000.0), rng.uniform(0.15, 0.65), rng.uniform(0.22, 0.40),
             rng.uniform(0.85, 1.25))
        f = gs.at(*x)
        cs.interpolate(table, axes, lens, np.array(x), out)
        ref = np.concatenate([np.atleast_1d(np.asarray(f[n], dtype=float)).ravel() for n, _ in gs._layout])
        assert np.array_equal(out, ref)
        law = LawPoint.from_schedule(f, gs.constants)
        for num, den in ((law.generator_num, law.generator_den), (law.shaping_num, law.shaping_den),
                         target_filter_tf(law)):
            py = realise_matrices(num, den)
            nb = cs.realise(np.atleast_2d(np.asarray(num, dtype=float)), np.asarray(den, dtype=float))
            assert all(np.array_equal(p, q) for p, q in zip(py, nb))
        t_num, t_den = target_filter_tf(law)
        nb_num, nb_den = cs.target_filter(law.model_omega_rad_s, law.model_zeta, law.delay_s)
        assert np.array_equal(np.atleast_2d(t_num), nb_num) and np.array_equal(t_den, nb_den)
