"""The TP-1538 data files: checksums, shapes, reshape order."""

import numpy as np

from f16_plant import aero_tables as t


def test_sha256_sums_match_the_shared_readme():
    assert t.verify_checksums() == {}


def test_breakpoints():
    assert t.ALPHA1_DEG[0] == -20 and t.ALPHA1_DEG[-1] == 90 and t.ALPHA1_DEG.size == 20
    assert t.ALPHA2_DEG[-1] == 45 and t.ALPHA2_DEG.size == 14
    assert t.BETA1_DEG.size == 19 and t.BETA1_DEG[0] == -30 and t.BETA1_DEG[-1] == 30
    np.testing.assert_array_equal(t.DH1_DEG, [-25, -10, 0, 10, 25])
    np.testing.assert_array_equal(t.DH2_DEG, [-25, 0, 25])


def test_reshape_order_example_from_the_readme():
    # README: Cx at alpha=-5, beta=-8, de=+25 is flat index 3 + 20*5 + 380*4 = 1623, -0.1304
    flat = np.array(t._path("CX0120_ALPHA1_BETA1_DH1_201.dat").read_text().split(), float)
    assert flat[1623] == -0.1304
    assert t.T_DH1[t.I_CX, 4, 5, 3] == -0.1304
    assert t.DH1_DEG[4] == 25 and t.BETA1_DEG[5] == -8 and t.ALPHA1_DEG[3] == -5


def test_stacked_shapes():
    assert t.T_DH1.shape == (3, 5, 19, 20)
    assert t.T_DH2.shape == (2, 3, 19, 20)
    assert t.T_AB1.shape == (7, 19, 20)
    assert t.T_AB2.shape == (9, 19, 14)
    assert t.T_A1.shape == (12, 20)
    assert t.T_A2.shape == (9, 14)
    np.testing.assert_array_equal(t.ETA_EL, [1.0, 1.0, 1.0, 1.0, 0.95])
