"""Aero build-up against the tables at grid points, and the range policy."""

import math

import numpy as np
import pytest
from f16_plant.aero import coefficients, coefficients_checked
from f16_plant.params import nominal

from f16_plant import aero_tables as t
from f16_plant import status

P_REF = nominal().with_xcg(0.35)  # xcg = xcg_ref: no CG-shift terms
V = 150.0


def grid(a_deg, b_deg):
    return list(t.ALPHA1_DEG).index(a_deg), list(t.BETA1_DEG).index(b_deg)


@pytest.mark.parametrize("a_deg,b_deg,de_deg", [(10.0, -4.0, -10.0), (30.0, 8.0, 25.0),
                                                (-15.0, 0.0, 0.0), (80.0, 20.0, 10.0)])
def test_lef_down_grid_point_equals_basic_tables(a_deg, b_deg, de_deg):
    """dLEF = 25 deg (w = 0), no rates, no aileron/rudder, xcg = xcg_ref: totals are the
    basic tables (plus the Brett corrections) exactly."""
    i, j = grid(a_deg, b_deg)
    k = list(t.DH1_DEG).index(de_deg)
    c, _ = coefficients_checked(a_deg, b_deg, de_deg, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    assert c[0] == pytest.approx(t.T_DH1[t.I_CX, k, j, i], abs=1e-12)
    assert c[2] == pytest.approx(t.T_DH1[t.I_CZ, k, j, i], abs=1e-12)
    assert c[4] == pytest.approx(t.T_DH1[t.I_CM, k, j, i] * t.ETA_EL[k] + t.T_A1[t.I_DCM, i], abs=1e-12)
    assert c[1] == pytest.approx(t.T_AB1[t.I_CY, j, i], abs=1e-12)
    if de_deg in t.DH2_DEG:
        k2 = list(t.DH2_DEG).index(de_deg)
        assert c[5] == pytest.approx(t.T_DH2[t.I_CN, k2, j, i] + t.T_A1[t.I_DCNBETA, i] * b_deg, abs=1e-12)
        assert c[3] == pytest.approx(t.T_DH2[t.I_CL, k2, j, i] + t.T_A1[t.I_DCLBETA, i] * b_deg, abs=1e-12)


def test_lef_up_gives_the_lef_table():
    """dLEF = 0 (w = 1), de = 0: Cx = Cx(a,b,0) + (Cx_lef - Cx(a,b,0)) = Cx_lef."""
    i, j = grid(10.0, 4.0)
    i2 = list(t.ALPHA2_DEG).index(10.0)
    c, _ = coefficients_checked(10.0, 4.0, 0.0, 0, 0, 0.0, 0, 0, 0, V, P_REF)
    assert c[0] == pytest.approx(t.T_AB2[t.I_CX_LEF, j, i2], abs=1e-12)
    assert c[2] == pytest.approx(t.T_AB2[t.I_CZ_LEF, j, i2], abs=1e-12)
    assert c[1] == pytest.approx(t.T_AB2[t.I_CY_LEF, j, i2], abs=1e-12)


def test_aileron_normalised_by_20_and_rudder_by_30():
    i, j = grid(15.0, -2.0)
    c, _ = coefficients_checked(15.0, -2.0, 0.0, 20.0, 0.0, 25.0, 0, 0, 0, V, P_REF)
    assert c[1] == pytest.approx(t.T_AB1[t.I_CY_A20, j, i], abs=1e-12)
    c, _ = coefficients_checked(15.0, -2.0, 0.0, 0.0, 30.0, 25.0, 0, 0, 0, V, P_REF)
    assert c[1] == pytest.approx(t.T_AB1[t.I_CY_R30, j, i], abs=1e-12)


@pytest.mark.parametrize("a_deg,b_deg", [(10.0, 4.0), (25.0, -8.0)])
def test_full_aileron_with_the_flap_up_gives_the_aileron_lef_tables(a_deg, b_deg):
    """dLEF = 0 (w = 1), de = 0, da = 20 deg: the NASA build-up sums to the aileron-with-LEF
    tables, Cl = Cl_a20_lef, Cn = Cn_a20_lef, CY = CY_a20_lef (plus the Brett beta terms). A sign
    error in the aileron-LEF increment (issue 13) passed every test before this one."""
    i, j = grid(a_deg, b_deg)
    i2 = list(t.ALPHA2_DEG).index(a_deg)
    c, _ = coefficients_checked(a_deg, b_deg, 0.0, 20.0, 0.0, 0.0, 0, 0, 0, V, P_REF)
    assert c[3] == pytest.approx(t.T_AB2[t.I_CL_A20_LEF, j, i2] + t.T_A1[t.I_DCLBETA, i] * b_deg, abs=1e-12)
    assert c[5] == pytest.approx(t.T_AB2[t.I_CN_A20_LEF, j, i2] + t.T_A1[t.I_DCNBETA, i] * b_deg, abs=1e-12)
    assert c[1] == pytest.approx(t.T_AB2[t.I_CY_A20_LEF, j, i2], abs=1e-12)


def test_multilinear_between_breakpoints():
    c1, _ = coefficients_checked(10.0, 2.0, -10.0, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    c2, _ = coefficients_checked(15.0, 2.0, -10.0, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    cm, _ = coefficients_checked(12.5, 2.0, -10.0, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    np.testing.assert_allclose(cm, 0.5 * (c1 + c2), atol=1e-12)


def test_xcg_shift_terms():
    """Cm(xcg) = Cm(xcg_ref) + Cz (xcg_ref - xcg); Cn(xcg) = Cn(ref) - Cy (xcg_ref - xcg) c/b."""
    args = (8.0, 5.0, -3.0, 4.0, -6.0, 10.0, 0.1, 0.05, -0.1, V)
    ref, _ = coefficients_checked(*args, P_REF)
    aft, _ = coefficients_checked(*args, P_REF.with_xcg(0.25))
    p = P_REF
    assert aft[4] - ref[4] == pytest.approx(ref[2] * 0.10, rel=1e-10)
    assert aft[5] - ref[5] == pytest.approx(-ref[1] * 0.10 * p.mac_m / p.span_m, rel=1e-10)


def test_intended_czq_lef_term():
    """dCz/dq = c/(2V) (CZq + w dCZq_lef) with dCZq_lef from CZ1420 (not the dCz_lef slip)."""
    i = list(t.ALPHA1_DEG).index(20.0)
    i2 = list(t.ALPHA2_DEG).index(20.0)
    q = 0.2
    c0, _ = coefficients_checked(20.0, 0.0, 0.0, 0, 0, 0.0, 0, 0.0, 0, V, P_REF)
    cq, _ = coefficients_checked(20.0, 0.0, 0.0, 0, 0, 0.0, 0, q, 0, V, P_REF)
    want = P_REF.mac_m / (2 * V) * (t.T_A1[t.I_CZQ, i] + t.T_A2[t.I_DCZQ_LEF, i2])
    assert (cq[2] - c0[2]) / q == pytest.approx(want, rel=1e-10)


def test_lef_increments_held_at_45_deg_above_45():
    """Above 45 deg the LEF increment (dLEF 0 minus dLEF 25) is the 45-deg one; flagged."""
    up45, f45 = coefficients_checked(45.0, 10.0, 0.0, 0, 0, 0.0, 0, 0, 0, V, P_REF)
    dn45, _ = coefficients_checked(45.0, 10.0, 0.0, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    up60, f60 = coefficients_checked(60.0, 10.0, 0.0, 0, 0, 0.0, 0, 0, 0, V, P_REF)
    dn60, _ = coefficients_checked(60.0, 10.0, 0.0, 0, 0, 25.0, 0, 0, 0, V, P_REF)
    np.testing.assert_allclose(up60 - dn60, up45 - dn45, atol=1e-12)
    assert f60 & status.LEF_HELD_45 and not f45 & status.LEF_HELD_45


@pytest.mark.parametrize("a,b,de,match", [(90.5, 0, 0, "angle of attack"), (-20.1, 0, 0, "angle of attack"),
                                          (10, 30.5, 0, "sideslip"), (10, 0, -25.5, "elevator")])
def test_outside_database_raises(a, b, de, match):
    with pytest.raises(status.EnvelopeError, match=match):
        coefficients_checked(a, b, de, 0, 0, 0, 0, 0, 0, V, P_REF)
    *_, flags = coefficients(float(a), float(b), float(de), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, V, P_REF.packed)
    assert flags & status.HARD


def test_edges_of_the_database_are_valid():
    for a in (-20.0, 90.0):
        c, _ = coefficients_checked(a, 30.0, 25.0, 21.5, 30.0, 25.0, 0, 0, 0, V, P_REF)
        assert np.all(np.isfinite(c))
    assert not math.isnan(c[0])


def test_python_callers_reach_one_float_specialisation_of_the_kernel():
    """``coefficients_checked`` hands the kernel floats, whatever the caller passes: each int /
    float mix was a specialisation of its own, compiled cold in 15-20 s (six of them in this
    module's tests, measured 2026-12-23)."""
    coefficients_checked(10, 0, -5, 0, 0, 25, 0, 0, 0, 150, P_REF)
    scalars = {tuple(str(t) for t in sig[:10]) for sig in coefficients.signatures}
    assert scalars == {("float64",) * 10}, scalars
