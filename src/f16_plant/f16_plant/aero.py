"""TP-1538 hi-fi aerodynamic build-up: six body-axis coefficients (Cx, Cy, Cz, Cl, Cm, Cn).

Equations: ``data/f16_hifi_aero/README.md`` (Russell 2003 ``nlplant.c`` after NASA TP-1538
pp. 37-40), with this project's decisions (``shared/docs/f16-validation-numbers.md``): the
intended LEF pitch-damping term dCZq_lef, aileron normalised by ``aileron_norm_deg`` (20 deg),
rudder by 30 deg, xcg shift terms, eta_el, delta_Cm, delta_CNbeta, delta_CLbeta.

Range policy (multilinear interpolation, never extrapolation): alpha outside -20..90 deg,
|beta| > 30 deg or |de| > 25 deg sets a hard status bit and returns zeros; the plant raises.
Above alpha = 45 deg the LEF tables end: every LEF increment is evaluated at 45 deg and
``LEF_HELD_45`` is set. The LEF weight w = 1 - dLEF/25 multiplies "LEF table - basic table"
as coded in every copy of nlplant.c (kept here, in one place: ``lef_weight``).
"""

import numpy as np
from numba import njit

from f16_plant import status
from f16_plant.aero_tables import (
    ALPHA1_DEG,
    ALPHA2_DEG,
    BETA1_DEG,
    DH1_DEG,
    DH2_DEG,
    ETA_EL,
    I_CL,
    I_CL_A20,
    I_CL_A20_LEF,
    I_CL_LEF,
    I_CL_R30,
    I_CLP,
    I_CLR,
    I_CM,
    I_CM_LEF,
    I_CMQ,
    I_CN,
    I_CN_A20,
    I_CN_A20_LEF,
    I_CN_LEF,
    I_CN_R30,
    I_CNP,
    I_CNR,
    I_CX,
    I_CX_LEF,
    I_CXQ,
    I_CY,
    I_CY_A20,
    I_CY_A20_LEF,
    I_CY_LEF,
    I_CY_R30,
    I_CYP,
    I_CYR,
    I_CZ,
    I_CZ_LEF,
    I_CZQ,
    I_DCLBETA,
    I_DCLP_LEF,
    I_DCLR_LEF,
    I_DCM,
    I_DCMQ_LEF,
    I_DCNBETA,
    I_DCNP_LEF,
    I_DCNR_LEF,
    I_DCXQ_LEF,
    I_DCYP_LEF,
    I_DCYR_LEF,
    I_DCZQ_LEF,
    T_A1,
    T_A2,
    T_AB1,
    T_AB2,
    T_DH1,
    T_DH2,
)
from f16_plant.params import (
    P_CBAR_M,
    P_CM_REF_SHIFT,
    P_DA_NORM_DEG,
    P_DR_NORM_DEG,
    P_K_CLB,
    P_K_CLDA,
    P_K_CLDR,
    P_K_CLP,
    P_K_CMDE,
    P_K_CMQ,
    P_K_CNB,
    P_K_CNDA,
    P_K_CNDR,
    P_K_CNR,
    P_K_CX,
    P_K_CYB,
    P_K_CZ,
    P_SPAN_M,
    P_XCG,
    P_XCG_REF,
)

ALPHA_MIN_DEG, ALPHA_MAX_DEG = ALPHA1_DEG[0], ALPHA1_DEG[-1]
ALPHA_LEF_MAX_DEG = ALPHA2_DEG[-1]
BETA_MAX_DEG = BETA1_DEG[-1]
DE_MAX_DEG = DH1_DEG[-1]
LEF_FULL_DEG = 25.0  # LEF deflection of the "LEF down" tables


@njit(cache=True, inline="always")
def _bracket(axis, v):
    """Index i and fraction t with axis[i] <= v <= axis[i+1] (v already range-checked)."""
    i = 0
    n = axis.size
    while i < n - 2 and v > axis[i + 1]:
        i += 1
    return i, (v - axis[i]) / (axis[i + 1] - axis[i])


@njit(cache=True, inline="always")
def _lin1(t1, layer, i, t):
    return t1[layer, i] * (1.0 - t) + t1[layer, i + 1] * t


@njit(cache=True, inline="always")
def _lin2(t2, layer, j, u, i, t):
    a = t2[layer, j, i] * (1.0 - t) + t2[layer, j, i + 1] * t
    b = t2[layer, j + 1, i] * (1.0 - t) + t2[layer, j + 1, i + 1] * t
    return a * (1.0 - u) + b * u


@njit(cache=True, inline="always")
def _lin3(t3, layer, k, s, j, u, i, t):
    return (_lin2(t3[layer], k, j, u, i, t) * (1.0 - s)
            + _lin2(t3[layer], k + 1, j, u, i, t) * s)


@njit(cache=True, inline="always")
def lef_weight(dlef_deg):
    """Weight of the 'LEF table - basic table' increments: 1 at dLEF = 0, 0 at 25 deg."""
    return 1.0 - dlef_deg / LEF_FULL_DEG


@njit(cache=True)
def coefficients(alpha_deg, beta_deg, de_deg, da_deg, dr_deg, dlef_deg, p_rps, q_rps, r_rps,
                 vt_mps, prm):
    """Total coefficients (Cx, Cy, Cz, Cl, Cm, Cn, flags), body axes, about the actual CG.

    Angles in deg (table look-up), body rates in rad/s, ``vt_mps`` true airspeed (m/s),
    ``prm`` the packed ``AircraftParams``. Forces: X = qbar S Cx etc.; moments:
    L = qbar S b Cl, M = qbar S c Cm, N = qbar S b Cn.
    """
    flags = 0
    if not (ALPHA_MIN_DEG <= alpha_deg <= ALPHA_MAX_DEG):
        flags |= status.ALPHA_OUT
    if not (-BETA_MAX_DEG <= beta_deg <= BETA_MAX_DEG):
        flags |= status.BETA_OUT
    if not (-DE_MAX_DEG <= de_deg <= DE_MAX_DEG):
        flags |= status.ELEVATOR_OUT
    if flags:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, flags
    a2_deg = alpha_deg
    if alpha_deg > ALPHA_LEF_MAX_DEG:
        a2_deg = ALPHA_LEF_MAX_DEG
        flags |= status.LEF_HELD_45

    ia, ta = _bracket(ALPHA1_DEG, alpha_deg)
    ih, th = _bracket(ALPHA1_DEG, a2_deg)  # alpha1 axis at the LEF-held alpha
    i2, t2 = _bracket(ALPHA2_DEG, a2_deg)
    jb, tb = _bracket(BETA1_DEG, beta_deg)
    k1, s1 = _bracket(DH1_DEG, de_deg)
    k2, s2 = _bracket(DH2_DEG, de_deg)

    cbar = prm[P_CBAR_M]
    span = prm[P_SPAN_M]
    dxcg = prm[P_XCG_REF] + prm[P_CM_REF_SHIFT] - prm[P_XCG]
    da_n = da_deg / prm[P_DA_NORM_DEG]
    dr_n = dr_deg / prm[P_DR_NORM_DEG]
    w = lef_weight(dlef_deg)
    kc = cbar / (2.0 * vt_mps)
    kb = span / (2.0 * vt_mps)

    # basic tables (k = 2 on DH1 and k = 1 on DH2 are de = 0)
    cx = _lin3(T_DH1, I_CX, k1, s1, jb, tb, ia, ta)
    cz = _lin3(T_DH1, I_CZ, k1, s1, jb, tb, ia, ta)
    cm = _lin3(T_DH1, I_CM, k1, s1, jb, tb, ia, ta)
    cn = _lin3(T_DH2, I_CN, k2, s2, jb, tb, ia, ta)
    cl = _lin3(T_DH2, I_CL, k2, s2, jb, tb, ia, ta)
    cy = _lin2(T_AB1, I_CY, jb, tb, ia, ta)
    eta = ETA_EL[k1] * (1.0 - s1) + ETA_EL[k1 + 1] * s1

    # LEF increments, at the held alpha
    dcx_lef = _lin2(T_AB2, I_CX_LEF, jb, tb, i2, t2) - _lin2(T_DH1[I_CX], 2, jb, tb, ih, th)
    dcz_lef = _lin2(T_AB2, I_CZ_LEF, jb, tb, i2, t2) - _lin2(T_DH1[I_CZ], 2, jb, tb, ih, th)
    dcm_lef = _lin2(T_AB2, I_CM_LEF, jb, tb, i2, t2) - _lin2(T_DH1[I_CM], 2, jb, tb, ih, th)
    dcn_lef = _lin2(T_AB2, I_CN_LEF, jb, tb, i2, t2) - _lin2(T_DH2[I_CN], 1, jb, tb, ih, th)
    dcl_lef = _lin2(T_AB2, I_CL_LEF, jb, tb, i2, t2) - _lin2(T_DH2[I_CL], 1, jb, tb, ih, th)
    cy_h = _lin2(T_AB1, I_CY, jb, tb, ih, th)
    cy_lef_h = _lin2(T_AB2, I_CY_LEF, jb, tb, i2, t2)
    dcy_lef = cy_lef_h - cy_h

    # rudder (30 deg) and aileron (20 deg) increments; the a20-with-LEF ones at the held alpha
    cn0 = _lin2(T_DH2[I_CN], 1, jb, tb, ia, ta)
    cl0 = _lin2(T_DH2[I_CL], 1, jb, tb, ia, ta)
    cn0_h = _lin2(T_DH2[I_CN], 1, jb, tb, ih, th)
    cl0_h = _lin2(T_DH2[I_CL], 1, jb, tb, ih, th)
    dcy_r30 = _lin2(T_AB1, I_CY_R30, jb, tb, ia, ta) - cy
    dcn_r30 = _lin2(T_AB1, I_CN_R30, jb, tb, ia, ta) - cn0
    dcl_r30 = _lin2(T_AB1, I_CL_R30, jb, tb, ia, ta) - cl0
    dcy_a20 = _lin2(T_AB1, I_CY_A20, jb, tb, ia, ta) - cy
    dcn_a20 = _lin2(T_AB1, I_CN_A20, jb, tb, ia, ta) - cn0
    dcl_a20 = _lin2(T_AB1, I_CL_A20, jb, tb, ia, ta) - cl0
    dcy_a20_h = _lin2(T_AB1, I_CY_A20, jb, tb, ih, th) - cy_h
    dcn_a20_h = _lin2(T_AB1, I_CN_A20, jb, tb, ih, th) - cn0_h
    dcl_a20_h = _lin2(T_AB1, I_CL_A20, jb, tb, ih, th) - cl0_h
    dcy_a20_lef = _lin2(T_AB2, I_CY_A20_LEF, jb, tb, i2, t2) - cy_lef_h - dcy_a20_h
    dcn_a20_lef = (_lin2(T_AB2, I_CN_A20_LEF, jb, tb, i2, t2)
                   - _lin2(T_AB2, I_CN_LEF, jb, tb, i2, t2) - dcn_a20_h)
    dcl_a20_lef = (_lin2(T_AB2, I_CL_A20_LEF, jb, tb, i2, t2)
                   - _lin2(T_AB2, I_CL_LEF, jb, tb, i2, t2) - dcl_a20_h)

    # damping derivatives (per rad/s after the c/2V, b/2V factors) and Brett corrections
    cxq = _lin1(T_A1, I_CXQ, ia, ta) + w * _lin1(T_A2, I_DCXQ_LEF, i2, t2)
    czq = _lin1(T_A1, I_CZQ, ia, ta) + w * _lin1(T_A2, I_DCZQ_LEF, i2, t2)
    cmq = _lin1(T_A1, I_CMQ, ia, ta) + w * _lin1(T_A2, I_DCMQ_LEF, i2, t2)
    cyp = _lin1(T_A1, I_CYP, ia, ta) + w * _lin1(T_A2, I_DCYP_LEF, i2, t2)
    cyr = _lin1(T_A1, I_CYR, ia, ta) + w * _lin1(T_A2, I_DCYR_LEF, i2, t2)
    cnp = _lin1(T_A1, I_CNP, ia, ta) + w * _lin1(T_A2, I_DCNP_LEF, i2, t2)
    cnr = _lin1(T_A1, I_CNR, ia, ta) + w * _lin1(T_A2, I_DCNR_LEF, i2, t2)
    clp = _lin1(T_A1, I_CLP, ia, ta) + w * _lin1(T_A2, I_DCLP_LEF, i2, t2)
    clr = _lin1(T_A1, I_CLR, ia, ta) + w * _lin1(T_A2, I_DCLR_LEF, i2, t2)
    dcnbeta = _lin1(T_A1, I_DCNBETA, ia, ta)
    dclbeta = _lin1(T_A1, I_DCLBETA, ia, ta)
    dcm = _lin1(T_A1, I_DCM, ia, ta)

    # the dispersion (f16_plant.uncertainty): scales (nominal 1) as trailing factors and the
    # reference shift (nominal 0) as an added term, in the undispersed order of operations, so
    # the nominal build-up is bit for bit the undispersed one
    k_cmde = prm[P_K_CMDE]
    if k_cmde != 1.0:
        cm0 = _lin2(T_DH1[I_CM], 2, jb, tb, ia, ta)      # de = 0
        cm = cm0 + k_cmde * (cm - cm0)
    cx_tot = (cx + w * dcx_lef + kc * cxq * q_rps) * prm[P_K_CX]
    cz_tot = (cz + w * dcz_lef + kc * czq * q_rps) * prm[P_K_CZ]
    cm_tot = cm * eta + cz_tot * dxcg + w * dcm_lef + kc * cmq * q_rps * prm[P_K_CMQ] + dcm
    cy_tot = (cy * prm[P_K_CYB] + w * dcy_lef + (dcy_a20 + w * dcy_a20_lef) * da_n + dcy_r30 * dr_n
              + kb * (cyr * r_rps + cyp * p_rps))
    cn_tot = (cn * prm[P_K_CNB] + w * dcn_lef - cy_tot * dxcg * (cbar / span)
              + (dcn_a20 + w * dcn_a20_lef) * da_n * prm[P_K_CNDA] + dcn_r30 * dr_n * prm[P_K_CNDR]
              + kb * (cnr * r_rps * prm[P_K_CNR] + cnp * p_rps) + dcnbeta * beta_deg * prm[P_K_CNB])
    cl_tot = (cl * prm[P_K_CLB] + w * dcl_lef + (dcl_a20 + w * dcl_a20_lef) * da_n * prm[P_K_CLDA]
              + dcl_r30 * dr_n * prm[P_K_CLDR]
              + kb * (clr * r_rps + clp * p_rps * prm[P_K_CLP]) + dclbeta * beta_deg * prm[P_K_CLB])
    return cx_tot, cy_tot, cz_tot, cl_tot, cm_tot, cn_tot, flags


def coefficients_checked(alpha_deg: float, beta_deg: float, de_deg: float, da_deg: float,
                         dr_deg: float, dlef_deg: float, p_rps: float, q_rps: float,
                         r_rps: float, vt_mps: float, params) -> tuple[np.ndarray, int]:
    """:func:`coefficients` for Python callers: raises ``EnvelopeError`` on a hard status bit.

    Returns ``(array([Cx, Cy, Cz, Cl, Cm, Cn]), flags)``; ``params`` is an ``AircraftParams``.
    The arguments go to the kernel as floats: each int / float mix would be a specialisation of
    its own, compiled cold in 15-20 s (six of them in the tests, measured 2026-12-23).
    """
    *c, flags = coefficients(*(float(x) for x in (alpha_deg, beta_deg, de_deg, da_deg, dr_deg, dlef_deg,
                                                  p_rps, q_rps, r_rps, vt_mps)), params.packed)
    if flags & status.HARD:
        raise status.EnvelopeError(flags, f"alpha={alpha_deg:.3f} deg, beta={beta_deg:.3f} deg, "
                                          f"de={de_deg:.3f} deg")
    return np.array(c), flags
