"""The AoA estimator's frame compiled for ``f16_sim.compiled_loop``: ``f16_estimator.estimator.
AoaEstimator.step`` (with its monitor and complementary filter) operation for operation, on the
estimator's state packed into arrays (``pack`` / ``unpack``). The model AoA and the filter product
are the estimator's own compiled functions (``solve_model_aoa``, ``filter_next``)."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from f16_estimator.estimator import NEEDED
from f16_estimator.filter import filter_next
from f16_estimator.kinematics import alpha_rate, cg_specific_force
from f16_estimator.model_aoa import solve_model_aoa
from f16_plant.sensors import IS
from f16_plant.units import G0_MPS2
from numba import njit

CAUSES = ("", "dropout", "residual", "range", "rate", "stuck")
# scalar state
(E_BIAS, E_DELTA, E_T, E_INIT, E_LAST, E_HAS_PREV, E_FAILED, E_CAUSE, E_TFAIL, E_OVER, E_FAST, E_NAN,
 E_PREV, E_HCOUNT, E_HHEAD, E_MCOUNT, E_MHEAD, E_SUSPECT, E_TOFF, N_E) = range(20)
# constants
(K_DT, K_RATE_TAU, K_BIAS_TAU, K_FADE, K_ORDER, K_THR, K_PERSIST, K_RMIN, K_RMAX, K_RATEMAX, K_SPREAD,
 K_MOTION, K_DROPOUT, K_MASS, K_S, K_CZ, K_SUSPECT, K_CLEAR, N_K) = range(19)
_NEEDED_IX = np.array([IS[n] for n in NEEDED])
(_P, _Q, _R, _FX, _FY, _FZ, _VT, _QBAR, _BETA, _PHI, _THETA, _ELEV, _LEF) = range(13)
_ALPHA = IS["alpha_rad"]


@njit(cache=True)
def _ptp(buf):
    lo, hi = buf[0], buf[0]
    for v in buf:
        if math.isnan(v):
            return math.nan
        lo, hi = min(lo, v), max(hi, v)
    return hi - lo


@njit(cache=True)
def step(sample, e, k, good, om_prev, om_dot, fx, hist, vbuf, ebuf, phi, gamma, r_acc, prm, out):
    """One frame; ``out`` = [alpha_used, alpha_hat, alpha_model, residual (rad), vane_failed,
    vane_suspect]."""
    dt = k[K_DT]
    for i in range(_NEEDED_IX.shape[0]):
        v = sample[_NEEDED_IX[i]]
        if math.isfinite(v):
            good[i] = v
    om0, om1, om2 = good[_P], good[_Q], good[_R]
    if e[E_HAS_PREV] != 0.0 and (math.isfinite(om0) and math.isfinite(om1) and math.isfinite(om2)
                                 and math.isfinite(om_prev[0]) and math.isfinite(om_prev[1])
                                 and math.isfinite(om_prev[2])):
        kk = dt / (k[K_RATE_TAU] + dt)
        om_dot[0] += kk * ((om0 - om_prev[0]) / dt - om_dot[0])
        om_dot[1] += kk * ((om1 - om_prev[1]) / dt - om_dot[1])
        om_dot[2] += kk * ((om2 - om_prev[2]) / dt - om_dot[2])
    om_prev[0], om_prev[1], om_prev[2] = om0, om1, om2
    e[E_HAS_PREV] = 1.0
    f_cg = cg_specific_force(np.array([good[_FX], good[_FY], good[_FZ]]), np.array([om0, om1, om2]), om_dot,
                             r_acc)
    f_x, f_z = f_cg[0], f_cg[2]
    init = e[E_INIT] != 0.0
    guess = fx[0] if init else sample[_ALPHA]
    a_m, ok = solve_model_aoa(f_z, good[_QBAR], good[_VT], good[_BETA], good[_ELEV], good[_LEF], good[_Q],
                              guess, e[E_LAST], k[K_MASS], k[K_S], k[K_CZ], prm)
    e[E_LAST] = a_m
    a_prev = fx[0] if init else (a_m - e[E_BIAS])
    a_dot = alpha_rate(a_prev, good[_BETA], good[_P], good[_Q], good[_R], f_x, f_z, good[_THETA], good[_PHI],
                       good[_VT], G0_MPS2)
    # complementary filter (f16_estimator.filter.ComplementaryFilter.step)
    am_in = a_m - e[E_BIAS] if ok else math.nan
    if not init:
        if math.isfinite(am_in):
            fx[:] = 0.0
            fx[0] = am_in
            e[E_INIT] = 1.0
            a_hat = fx[0]
        else:
            a_hat = math.nan
    else:
        if not math.isfinite(am_in):
            fx[0] += dt * (a_dot + (fx[1] if k[K_ORDER] == 2 else 0.0))
        else:
            fx[:] = filter_next(phi, fx, gamma, am_in, a_dot)
        a_hat = fx[0]
    # the vane monitor (f16_estimator.monitor.VaneMonitor.update)
    vane = sample[_ALPHA]
    was_failed = e[E_FAILED] != 0.0
    if not was_failed:
        cause = 0
        if not math.isfinite(vane):
            e[E_NAN] += 1
            if e[E_NAN] >= k[K_DROPOUT]:
                cause = 1
        else:
            e[E_NAN] = 0
            r = vane - a_hat
            if abs(r) > k[K_SUSPECT]:
                e[E_SUSPECT] = 1.0
            elif abs(r) <= k[K_CLEAR]:
                e[E_SUSPECT] = 0.0
            e[E_OVER] = e[E_OVER] + 1 if abs(r) > k[K_THR] else 0
            if e[E_OVER] * dt >= k[K_PERSIST] - 1e-9:
                cause = 2
            if not k[K_RMIN] <= vane <= k[K_RMAX]:
                cause = cause if cause else 3
            if math.isfinite(e[E_PREV]):
                e[E_FAST] = e[E_FAST] + 1 if abs(vane - e[E_PREV]) / dt > k[K_RATEMAX] else 0
                if e[E_FAST] >= 2:
                    cause = cause if cause else 4
            e[E_PREV] = vane
            n = vbuf.shape[0]
            slot = (int(e[E_MHEAD]) + int(e[E_MCOUNT])) % n
            if e[E_MCOUNT] < n:
                e[E_MCOUNT] += 1
            else:
                e[E_MHEAD] = (e[E_MHEAD] + 1) % n
            vbuf[slot], ebuf[slot] = vane, a_hat
            if e[E_MCOUNT] == n:
                spread, motion = _ptp(vbuf), _ptp(ebuf)
                if spread < k[K_SPREAD] and motion > k[K_MOTION]:
                    cause = cause if cause else 5
        if cause:
            e[E_FAILED], e[E_CAUSE], e[E_TFAIL] = 1.0, cause, e[E_T]
    failed = e[E_FAILED] != 0.0
    resid = vane - a_hat if math.isfinite(vane) else math.nan
    nh = hist.shape[0]
    if not failed and e[E_SUSPECT] == 0.0:
        if ok and math.isfinite(vane):
            e[E_BIAS] += dt / k[K_BIAS_TAU] * ((a_m - vane) - e[E_BIAS])
        slot = (int(e[E_HHEAD]) + int(e[E_HCOUNT])) % nh
        if e[E_HCOUNT] < nh:
            e[E_HCOUNT] += 1
        else:
            e[E_HHEAD] = (e[E_HHEAD] + 1) % nh
        hist[slot] = resid
        e[E_TOFF] = math.nan
        used = vane
    else:                                               # off the vane: declared or suspect
        if math.isnan(e[E_TOFF]):
            e[E_DELTA] = 0.0
            for m in range(int(e[E_HCOUNT])):                 # the oldest finite value in the buffer
                v = hist[(int(e[E_HHEAD]) + m) % nh]
                if math.isfinite(v):
                    e[E_DELTA] = v
                    break
            e[E_TOFF] = e[E_T]
        used = a_hat + e[E_DELTA] * math.exp(-(e[E_T] - e[E_TOFF]) / k[K_FADE])
    e[E_T] += dt
    out[0], out[1], out[2], out[3], out[4] = used, a_hat, a_m, resid, 1.0 if failed else 0.0
    out[5] = 1.0 if not failed and e[E_SUSPECT] != 0.0 else 0.0


def _ring(d: deque) -> tuple[np.ndarray, int]:
    buf = np.full(d.maxlen, np.nan)
    buf[:len(d)] = list(d)
    return buf, len(d)


def pack(est) -> tuple:
    """The estimator's state and constants as the arrays ``step`` flies (copies)."""
    st, mon, ms = est.st, est.monitor, est.monitor.s
    e = np.zeros(N_E)
    e[E_BIAS], e[E_DELTA], e[E_T], e[E_INIT] = est.bias, est._delta, est.t, est.filter.initialised
    e[E_LAST], e[E_HAS_PREV] = est.model.last, est._omega_prev is not None
    e[E_FAILED], e[E_CAUSE], e[E_TFAIL] = mon.failed, CAUSES.index(mon.cause), mon.t_fail
    e[E_OVER], e[E_FAST], e[E_NAN], e[E_PREV] = mon._over, mon._fast, mon._nan, mon._prev
    e[E_SUSPECT], e[E_TOFF] = mon._suspect, est._t_off
    hist, e[E_HCOUNT] = _ring(est._hist)
    vbuf, e[E_MCOUNT] = _ring(mon._vane)
    ebuf, _ = _ring(mon._est)
    k = np.zeros(N_K)
    k[K_DT], k[K_RATE_TAU], k[K_BIAS_TAU], k[K_FADE] = est.dt, st.rate_filter_s, st.bias_time_s, st.fade_s
    k[K_ORDER], k[K_THR], k[K_PERSIST] = est.filter.order, ms.residual_threshold_rad, ms.persistence_s
    k[K_RMIN], k[K_RMAX], k[K_RATEMAX] = ms.range_min_rad, ms.range_max_rad, ms.rate_max_rad_s
    k[K_SPREAD], k[K_MOTION], k[K_DROPOUT] = ms.stuck_spread_rad, ms.stuck_motion_rad, ms.dropout_samples
    k[K_MASS], k[K_S], k[K_CZ] = est.model.mass, est.model.s, est.model.cz_scale
    k[K_SUSPECT], k[K_CLEAR] = ms.suspect_threshold_rad, ms.suspect_clear_rad
    good = np.array([est._good[n] for n in NEEDED])
    om_prev = np.array(est._omega_prev if est._omega_prev is not None else np.full(3, np.nan), dtype=float)
    arrays = (good, om_prev, np.array(est._omega_dot, dtype=float), np.array(est.filter.x, dtype=float),
              hist, vbuf, ebuf, est.filter.phi, est.filter.gamma, np.ascontiguousarray(est.r_acc),
              est.model.prm)
    return e, k, arrays


def unpack(est, e: np.ndarray, arrays: tuple) -> None:
    """Write the flown state back into the estimator object."""
    good, om_prev, om_dot, fx, hist, vbuf, ebuf = arrays[:7]
    mon = est.monitor
    est.bias, est._delta, est.t = float(e[E_BIAS]), float(e[E_DELTA]), float(e[E_T])
    est.filter.x, est.filter.initialised = fx.copy(), bool(e[E_INIT])
    est.model.last = float(e[E_LAST])
    est._good = {n: float(v) for n, v in zip(NEEDED, good)}
    est._omega_prev = om_prev.copy() if e[E_HAS_PREV] else None
    est._omega_dot = om_dot.copy()
    mon.failed, mon.cause, mon.t_fail = bool(e[E_FAILED]), CAUSES[int(e[E_CAUSE])], float(e[E_TFAIL])
    mon._over, mon._fast, mon._nan = int(e[E_OVER]), int(e[E_FAST]), int(e[E_NAN])
    mon._prev = float(e[E_PREV])
    mon._suspect, est._t_off = bool(e[E_SUSPECT]), float(e[E_TOFF])
    for d, buf, n, head in ((est._hist, hist, int(e[E_HCOUNT]), int(e[E_HHEAD])),
                            (mon._vane, vbuf, int(e[E_MCOUNT]), int(e[E_MHEAD])),
                            (mon._est, ebuf, int(e[E_MCOUNT]), int(e[E_MHEAD]))):
        d.clear()
        d.extend(buf[(head + m) % len(buf)] for m in range(n))
