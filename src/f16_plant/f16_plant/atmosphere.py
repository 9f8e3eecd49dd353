"""Atmosphere and gravity: U.S. Standard Atmosphere 1976 and the Stevens & Lewis air-data fit.

ISA 1976 (NOAA-S/T 76-1562, Table 4): geopotential altitude H = r0 h / (r0 + h) with
r0 = 6 356 766 m; layers 0-11 km (lapse -6.5 K/km), 11-20 km (isothermal 216.65 K) and
20-32 km (+1 K/km); p from the hydrostatic equation, rho = p / (R T), a = sqrt(gamma R T).
Valid for geometric altitude -500..32 000 m; outside, ``ok`` is False (the plant raises).
Gravity: g0 (r0 / (r0 + h))^2 (same r0), or a constant.

The Stevens & Lewis / Russell air-data fit (``nlplant.c`` ``atmos``; AeroBench ``adc.py``) is
kept for validation against the published Russell numbers: T = 519 (1 - 0.703e-5 h_ft) R
(390 R above 35 000 ft), rho = 2.377e-3 (1 - 0.703e-5 h_ft)^4.14 slug/ft^3, ps = 1715 rho T.
"""

import math

from numba import njit

from f16_plant.units import FT, G0_MPS2, PSF, RANKINE, SLUG_FT3

R0_M = 6356766.0  # effective Earth radius of ISA 1976, m
R_AIR = 287.05287  # specific gas constant of air, J/(kg K) (ISA 1976: R*/M0)
GAMMA_AIR = 1.4
T0_K = 288.15
P0_PA = 101325.0
H_MIN_M = -500.0
H_MAX_M = 32000.0
# Layer bases (geopotential m), base temperatures (K), lapse rates (K/m); base pressures are
# computed at import from the hydrostatic equation so they are consistent to round-off.
_H_BASE = (0.0, 11000.0, 20000.0)
_T_BASE = (T0_K, 216.65, 216.65)
_LAPSE = (-0.0065, 0.0, 0.001)


def _layer_pressure(p_base: float, t_base: float, lapse: float, dh: float) -> float:
    if lapse == 0.0:
        return p_base * math.exp(-G0_MPS2 * dh / (R_AIR * t_base))
    return p_base * ((t_base + lapse * dh) / t_base) ** (-G0_MPS2 / (R_AIR * lapse))


_P1 = _layer_pressure(P0_PA, _T_BASE[0], _LAPSE[0], _H_BASE[1] - _H_BASE[0])
_P2 = _layer_pressure(_P1, _T_BASE[1], _LAPSE[1], _H_BASE[2] - _H_BASE[1])
_EXP0 = -G0_MPS2 / (R_AIR * _LAPSE[0])
_EXP2 = -G0_MPS2 / (R_AIR * _LAPSE[2])


@njit(cache=True)
def isa1976(h_m):
    """ISA 1976 at geometric altitude ``h_m`` (m): (T_K, p_Pa, rho_kgm3, a_mps, ok)."""
    ok = H_MIN_M <= h_m <= H_MAX_M
    hg = R0_M * h_m / (R0_M + h_m)
    if hg < 11000.0:
        t = T0_K - 0.0065 * hg
        p = P0_PA * (t / T0_K) ** _EXP0
    elif hg < 20000.0:
        t = 216.65
        p = _P1 * math.exp(-G0_MPS2 * (hg - 11000.0) / (R_AIR * t))
    else:
        t = 216.65 + 0.001 * (hg - 20000.0)
        p = _P2 * (t / 216.65) ** _EXP2
    rho = p / (R_AIR * t)
    return t, p, rho, math.sqrt(GAMMA_AIR * R_AIR * t), ok


@njit(cache=True)
def stevens_lewis_air(h_m):
    """Stevens & Lewis / Russell air-data fit at ``h_m`` (m): (T_K, p_Pa, rho, a_mps, ok)."""
    h_ft = h_m / FT
    ok = H_MIN_M <= h_m <= H_MAX_M
    tfac = 1.0 - 0.703e-5 * h_ft
    t_r = 390.0 if h_ft >= 35000.0 else 519.0 * tfac
    rho_sl = 2.377e-3 * tfac**4.14
    a_fps = math.sqrt(1.4 * 1716.3 * t_r)
    ps_psf = 1715.0 * rho_sl * t_r
    return t_r * RANKINE, ps_psf * PSF, rho_sl * SLUG_FT3, a_fps * FT, ok


@njit(cache=True)
def atmosphere(h_m, model):
    """Dispatch on ``model`` (0 = ISA 1976, 1 = Stevens & Lewis): (T_K, p_Pa, rho, a, ok)."""
    if model == 0:
        return isa1976(h_m)
    return stevens_lewis_air(h_m)


@njit(cache=True)
def gravity(h_m, model, g_const_mps2):
    """Gravity (m/s^2): model 0 = g0 (r0/(r0+h))^2, model 1 = ``g_const_mps2``."""
    if model == 0:
        return G0_MPS2 * (R0_M / (R0_M + h_m)) ** 2
    return g_const_mps2
