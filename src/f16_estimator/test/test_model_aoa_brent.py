"""The compiled Brent root of the model AoA (``brent_root``) is scipy.optimize.brentq's, to the bit."""

import math

import numpy as np
import scipy.optimize
from f16_estimator.model_aoa import XTOL_DEG, _residual, brent_root

from f16_plant import nominal


def test_brent_root_equals_scipy_brentq_bit_for_bit():
    prm = nominal().packed
    rng = np.random.default_rng(7)
    n = 0
    for _ in range(400):
        args = (rng.uniform(-5, 5), rng.uniform(-20, 20), rng.uniform(0, 25), rng.uniform(-0.5, 0.5),
                rng.uniform(60, 250), rng.uniform(-1.5, 0.2), rng.uniform(0.9, 1.1), prm)
        lo, hi = sorted(rng.uniform(-10, 45, 2))
        f_lo, f_hi = _residual(lo, *args), _residual(hi, *args)
        if not f_lo * f_hi < 0:
            continue
        ref = scipy.optimize.brentq(_residual, lo, hi, args=args, xtol=XTOL_DEG)
        root, status = brent_root(lo, hi, XTOL_DEG, *args)
        assert status == 0 and root == ref, (lo, hi, root, ref)
        n += 1
    assert n > 100


def test_brent_root_reports_no_sign_change():
    prm = nominal().packed
    args = (0.0, 0.0, 0.0, 0.0, 150.0, -100.0, 1.0, prm)        # C_Z never reaches +100
    root, status = brent_root(0.0, 10.0, XTOL_DEG, *args)
    assert status == 1 and not math.isnan(root)
