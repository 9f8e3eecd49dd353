"""Stevens & Lewis / Huo F100 engine model: throttle gearing, power lag, thrust tables.

Stevens, Lewis & Johnson, *Aircraft Control and Simulation*, 3rd ed., sec. 2.7 / 3.x
(Fortran ``TGEAR``, ``PDOT``, ``RTAU``, ``THRUST``); tables in ``data/engine_stevens_lewis.yaml``.
Power P is in percent (0..100): P < 50 interpolates idle..military, P >= 50 military..max.
Interpolation is bilinear in (altitude, Mach) on the 10 000-ft x 0.2-Mach grid as in the
Fortran; the model is valid for Mach <= 1 and 0 <= h <= 15 240 m: outside, the tables are held
at their edge (no extrapolation) and ``ENGINE_ENVELOPE`` is set.
"""

from importlib import resources

import numpy as np
import yaml
from numba import njit

from f16_plant import status
from f16_plant.units import FT, LBF


def _load_tables() -> dict:
    text = resources.files("f16_plant").joinpath("data/engine_stevens_lewis.yaml").read_text()
    d = yaml.safe_load(text)
    out = {}
    for key in ("idle_lbf", "mil_lbf", "max_lbf"):
        t = np.asarray(d[key], dtype=float)
        if t.shape != (6, 6) or not np.all(np.isfinite(t)):
            raise ValueError(f"engine table {key}: expected finite (6, 6), found {t.shape}")
        out[key] = t
    if d["mach"] != [0.0, 0.2, 0.4, 0.6, 0.8, 1.0] or d["altitude_ft"] != list(range(0, 60000, 10000)):
        raise ValueError("engine tables: breakpoints differ from the 0.2-Mach x 10 000-ft grid")
    return out


_TABLES = _load_tables()
# [Mach row, altitude column], lbf
THRUST_IDLE_LBF = _TABLES["idle_lbf"]
THRUST_MIL_LBF = _TABLES["mil_lbf"]
THRUST_MAX_LBF = _TABLES["max_lbf"]
H_MAX_M = 50000.0 * FT  # 15 240 m
MACH_MAX = 1.0


@njit(cache=True)
def tgear(throttle):
    """Commanded power (percent) for throttle 0..1 (S&L TGEAR)."""
    if throttle <= 0.77:
        return 64.94 * throttle
    return 217.38 * throttle - 117.38


@njit(cache=True)
def rtau(dp_pct):
    """Reciprocal time constant (1/s) of the power lag for a power error ``dp_pct`` (S&L RTAU)."""
    if dp_pct <= 25.0:
        return 1.0
    if dp_pct >= 50.0:
        return 0.1
    return 1.9 - 0.036 * dp_pct


@njit(cache=True)
def power_rate(power_pct, power_cmd_pct):
    """dP/dt (percent/s) of the power lag (S&L PDOT), switching rate and target at 50 %."""
    if power_cmd_pct >= 50.0:
        if power_pct >= 50.0:
            target, rate = power_cmd_pct, 5.0
        else:
            target, rate = 60.0, rtau(60.0 - power_pct)
    else:
        if power_pct >= 50.0:
            target, rate = 40.0, 5.0
        else:
            target, rate = power_cmd_pct, rtau(power_cmd_pct - power_pct)
    return rate * (target - power_pct)


@njit(cache=True, inline="always")
def _table(tab, m, dm, i, dh):
    s = tab[m, i] * (1.0 - dh) + tab[m, i + 1] * dh
    t = tab[m + 1, i] * (1.0 - dh) + tab[m + 1, i + 1] * dh
    return s + (t - s) * dm


@njit(cache=True)
def thrust(power_pct, h_m, mach):
    """Installed thrust (N) at power (percent), altitude (m) and Mach: (thrust_n, flags)."""
    flags = 0
    if h_m < 0.0 or h_m > H_MAX_M or mach < 0.0 or mach > MACH_MAX:
        flags |= status.ENGINE_ENVELOPE
    h = min(max(h_m / FT, 0.0), 50000.0) * 1.0e-4
    i = min(int(h), 4)
    dh = h - i
    rm = 5.0 * min(max(mach, 0.0), MACH_MAX)
    m = min(int(rm), 4)
    dm = rm - m
    t_mil = _table(THRUST_MIL_LBF, m, dm, i, dh)
    if power_pct < 50.0:
        t_idle = _table(THRUST_IDLE_LBF, m, dm, i, dh)
        t_lbf = t_idle + (t_mil - t_idle) * power_pct * 0.02
    else:
        t_max = _table(THRUST_MAX_LBF, m, dm, i, dh)
        t_lbf = t_mil + (t_max - t_mil) * (power_pct - 50.0) * 0.02
    return t_lbf * LBF, flags
