"""The offline closed loop compiled (issue 14, item 5): the runner's plant step, sensor link,
supervisor frame and flight control system frame in one numba loop, flying the Python objects'
own arrays in place, so it gives the same bits as the Python path (``f16_sim.runner``), which
stays the reference.

The gain reschedule (every ``reschedule_s``) is compiled too (``f16_fcs.compiled_schedule``: the
interpolation, realisations and target filter of ``LongitudinalLaw._reschedule`` to the bit;
``f16_fcs.compiled_discrete``: the discretisation with ``DiscreteLti``'s bits, or, where that module
does not cover a case or NumPy's LAPACK is not found, ``_discretise`` in object mode); the law
object's ``law`` / ``fields`` are not updated after a compiled flight (its blocks' matrices and
states are).
What the loop hands back to Python (an *event*; the loop resumes where it stopped):
- a scheduling-variable excursion (the FCS's log line, ``FlightControlSystem._track_excursions``);
- progress every 500 frames, and the end (or an envelope abort, with the time and status bits).

Which flights it flies (``eligible``): every flight without transport faults (message loss or
added latency on the sensor link, which the Python path flies), with or without sensor faults and
the AoA estimator (``f16_sim.compiled_estimator``). The arithmetic is the Python path's,
operation for operation; the small matrix products are the shared
``f16_fcs.discrete.lti_output`` / ``lti_next``, and the law's arithmetic is the FCS's own compiled
steps, not a copy: ``f16_fcs.longitudinal`` (tracked error, feedback sum, limit and anti-windup),
``f16_fcs.lateral.sas_step``, ``f16_fcs.autothrottle.throttle_step``, ``f16_fcs.protection``.
``tests/test_compiled_loop.py`` checks equality bit for bit on every shipped scenario it flies.
"""

from __future__ import annotations

import math

import numpy as np
from f16_fcs.autothrottle import throttle_step
from f16_fcs.discrete import lti_next, lti_output, trim_mach
from f16_fcs.fcs import ENGAGE_FADE_S, EXCURSION_HYSTERESIS, INPUTS
from f16_fcs.lateral import sas_step
from f16_fcs.longitudinal import feedback_rad, limit_and_integrate, tracked_error_g
from f16_fcs.protection import limit_command, nz_at_alpha
from f16_fcs.schedule import VARIABLES
from f16_plant.atmosphere import GAMMA_AIR
from f16_plant.plant import derivative, evaluate, rk4_step_from
from f16_plant.sensors import IS, IS_CH, update_channels
from f16_plant.topic_contract import CHANNEL_INDEX, SENSOR_TOPICS
from f16_plant.transport import MAX_INPUT_AGE_S
from f16_plant.units import G0_MPS2
from numba import njit, objmode

from f16_fcs import compiled_discrete as cdisc
from f16_fcs import compiled_schedule as csch
from f16_plant import status
from f16_sim import compiled_estimator

EV_DONE, EV_EXCURSION, EV_PROGRESS, EV_ABORT, EV_STALE, EV_QUEUE_FULL = range(6)
PROGRESS_FRAMES = 500

# the loop's scalar state (float64 vector ``s``)
(S_STEP, S_PHASE, S_J, S_K, S_FLAGS, S_UI, S_CMD, S_LT, S_TSCHED, S_NCLAST, S_SAT, S_VREF, S_THREF,
 S_PHIREF, S_RLP, S_AT_T0, S_AT_I, S_AT_VREF, S_THR, S_ATON, S_FRAMES, S_FAULTS, S_PROT, S_NZLIM,
 S_OUTMASK, S_NALIM, S_ABORT_T, S_ABORT_FLAGS, S_EV_PS, S_EV_MACH, S_MASK_OLD, N_S) = range(32)
# constants (float64 vector ``c``)
(C_DT, C_FDT, C_RATIO, C_NSTEPS, C_WARM_NS, C_DT_NS, C_MAXAGE_NS, C_DELAY, C_EXTRA, C_K0,
 C_RESCHED, C_CV, C_DEMIN, C_DEMAX, C_DERATE, C_GSCALE, C_KED, C_KDD, C_KI, C_ATRIM, C_ETRIM,
 C_FPG, C_HAS_FORCE, C_SPEED_REF,
 C_LKP, C_LKPHI, C_LKR, C_LWO, C_LKBETA, C_LBANK, C_LQREF, C_LGSMAX, C_LLIMA, C_LLIMR,
 C_AKP, C_AKI, C_PALIM, C_PLEAD, C_PONSET, C_PGAIN, C_PNZMAX, C_PNZMIN, C_PMASS, C_PSW,
 C_XCG, C_WF, C_TWO, C_HAS_EST, C_TAU, C_CDISC, C_CVLIM, C_TBAND, C_NZTRIM, N_C) = range(54)
_INPUT_INDEX = np.array([IS[n] for n in INPUTS])
_WIDTH = max(len(v) for v in CHANNEL_INDEX.values())
_TOPIC_CH = np.array([np.pad(ix, (0, _WIDTH - len(ix)), constant_values=-1)     # each topic's channels,
                      for ix in (CHANNEL_INDEX[t.name] for t in SENSOR_TOPICS)], dtype=np.int64)   # -1 padded
_CH_POS = np.array([IS[n] for n in IS_CH])
_NZ, _FZ, _ALPHA_S = IS["nz_g"], IS_CH["fz_mps2"], IS["alpha_rad"]
# INPUTS positions of the FCS's named inputs
(_VT, _AL, _Q, _TH, _NZI, _PS, _MA, _P, _R, _PHI, _BE) = (INPUTS.index(n) for n in (
    "vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g", "ps_pa", "mach", "p_rps", "r_rps", "phi_rad",
    "beta_rad"))


def eligible(sc) -> bool:
    """Whether the compiled loop flies ``sc`` (see the module docstring)."""
    tr = sc.transport
    return not str(tr.get("loss_topics", "")) and not str(tr.get("delay_topics", ""))


@njit(cache=True)
def _channel_values(ring, k, lat):
    n = ring.shape[0]
    out = np.empty(lat.shape[0])
    for j in range(lat.shape[0]):
        out[j] = ring[(k - lat[j]) % n, j] if k - lat[j] >= 0 else np.nan
    return out


@njit(cache=True)
def _assemble(vals, out):
    for j in range(vals.shape[0]):
        out[_CH_POS[j]] = vals[j]
    out[_NZ] = -vals[_FZ] / G0_MPS2


@njit(cache=True)
def _update_faulted(k, t_s, truth, sens, flt):
    """``SensorSuite.update``'s path with faults (same arithmetic, in place)."""
    src, lagged, alpha_f, bias, sigma, period, quantum, held, ring, lat, noise = sens
    f_ch, f_kind, f_start, f_dur, f_val, stuck_val, stuck_set, fnoise, fstate = flt
    nz = noise[k - int(fstate[1])]
    meas = np.empty(src.shape[0])
    for j in range(src.shape[0]):
        lagged[j] += alpha_f[j] * (truth[src[j]] - lagged[j])
        meas[j] = lagged[j] + bias[j] + sigma[j] * nz[j]
    for m in range(f_ch.shape[0]):
        if not f_start[m] <= t_s < f_start[m] + f_dur[m]:
            continue
        j, kind = f_ch[m], f_kind[m]
        if kind == 0:                                   # stuck at the value when it started
            if stuck_set[m] == 0:
                stuck_val[m], stuck_set[m] = held[j], 1
            meas[j] = stuck_val[m]
        elif kind == 1:
            meas[j] += f_val[m]
        elif kind == 2:
            meas[j] += f_val[m] * (t_s - f_start[m])
        elif kind == 3:
            meas[j] += f_val[m] * fnoise[int(fstate[0])]
            fstate[0] += 1
        else:
            meas[j] = np.nan
    row = k % ring.shape[0]
    for j in range(src.shape[0]):
        m_j = np.round(meas[j] / quantum[j]) * quantum[j] if quantum[j] > 0 else meas[j]
        if k % period[j] == 0:
            held[j] = m_j
        ring[row, j] = held[j]


@njit(cache=True)
def _reschedule(ps, mach, vt, s, c, sched, lon, lon_k):
    """``LongitudinalLaw._reschedule`` at the validated static pressure (Pa), Mach and airspeed
    (m/s): the trims at ``discrete.trim_mach``."""
    table, axes, lens, off, flat, gen_cols = sched
    (_, _, _, _, _, g_phi, g_gam, g_c, g_d, _, t_phi, t_gam, t_c, t_d, t_x, w_phi, w_gam, w_c, w_d, _, _, _,
     _) = lon
    k_plant, k_shaping = lon_k
    csch.interpolate(table, axes, lens, np.array([ps, mach, c[C_XCG], c[C_WF]]), flat)
    k_plant[:] = flat[off[0]:off[0] + 4]
    c[C_KED], c[C_KDD] = flat[off[1]], flat[off[2]]
    k_shaping[:] = flat[off[3]:off[3] + 3]
    c[C_KI] = flat[off[4]]
    ag, bg, cg, dg = csch.realise(flat[off[7]:off[7] + 6 * gen_cols].copy().reshape((6, gen_cols)),
                                  flat[off[8]:off[8] + gen_cols].copy())
    aw, bw, cw, dw = csch.realise(flat[off[5]:off[5] + 4].copy().reshape((1, 4)),
                                  flat[off[6]:off[6] + 4].copy())
    num, den = csch.target_filter(flat[off[9]], flat[off[10]], c[C_TAU])
    at, bt, ct, dt = csch.realise(num, den)
    if not (c[C_CDISC] != 0.0 and _discretise_compiled(ag, bg, aw, bw, at, bt, s[S_NCLAST], c[C_FDT], lon)):
        ng, nw, nt = ag.shape[0], aw.shape[0], at.shape[0]
        tail = np.array([s[S_NCLAST], c[C_FDT], ng, nw, nt])
        buf = np.concatenate((ag.ravel(), bg.ravel(), aw.ravel(), bw.ravel(), at.ravel(), bt.ravel(),
                              t_phi.ravel(), t_gam.ravel(), t_x, tail))
        with objmode(out="float64[::1]"):                     # one array each way: boxing is the cost
            out = _discretise(buf)
        k = 0
        for mat, n in ((g_phi, ng * ng), (g_gam, ng), (w_phi, nw * nw), (w_gam, nw), (t_phi, nt * nt),
                       (t_gam, nt)):
            mat[:] = out[k:k + n].reshape(mat.shape)
            k += n
        t_x[:] = out[k:k + nt]
    g_c[:], g_d[:], w_c[:], w_d[:], t_c[:], t_d[:] = cg, dg, cw, dw, ct, dt
    trims = np.empty_like(flat)
    csch.interpolate(table, axes, lens, np.array([ps, trim_mach(mach, vt, s[S_VREF], c[C_TBAND]), c[C_XCG],
                                                  c[C_WF]]), trims)
    c[C_ATRIM], c[C_ETRIM], c[C_NZTRIM] = trims[off[11]], trims[off[12]], trims[off[13]]


@njit(cache=True)
def _discretise_compiled(ag, bg, aw, bw, at, bt, hold, dt_s, lon):
    """``_discretise`` compiled (``f16_fcs.compiled_discrete``, same bits) into the law's blocks;
    False, with nothing written, where a step is not covered (the caller then uses ``_discretise``)."""
    (_, _, _, _, _, g_phi, g_gam, _, _, _, t_phi, t_gam, _, _, t_x, w_phi, w_gam, _, _, _, _, _, _) = lon
    hold_u = np.array([hold])
    ok_g, gp, gg = cdisc.zoh(ag, bg, dt_s)
    ok_w, wp, wg = cdisc.zoh(aw, bw, dt_s)
    ok_o, x_old = cdisc.steady_state(t_phi, t_gam, hold_u)
    ok_t, tp, tg = cdisc.zoh(at, bt, dt_s)
    if not (ok_g and ok_w and ok_o and ok_t):
        return False
    ok_n, x_new = cdisc.steady_state(tp, tg, hold_u)
    if not ok_n:
        return False
    g_phi[:], g_gam[:], w_phi[:], w_gam[:], t_phi[:], t_gam[:] = gp, gg, wp, wg, tp, tg
    t_x[:] = x_new + (t_x - x_old)
    return True


def _discretise(buf: np.ndarray) -> np.ndarray:
    """The re-discretisation of ``DiscreteLti.reschedule`` for the generator, the shaping filter and
    the target filter (kept at the equilibrium of the command it flies), with its own functions
    (scipy's exponential, numpy's solve); called from the compiled loop in object mode. ``buf``:
    A_g, B_g, A_w, B_w, A_t, B_t, the target's Phi, Gamma and x, then [n_c, dt, n_g, n_w, n_t];
    returns Phi_g, Gamma_g, Phi_w, Gamma_w, Phi_t, Gamma_t, x_t, flattened."""
    from f16_fcs.discrete import steady_state, zoh

    hold_u, dt_s = buf[-5:-4], float(buf[-4])
    ng, nw, nt = int(buf[-3]), int(buf[-2]), int(buf[-1])
    parts, k = [], 0
    for rows, cols in ((ng, ng), (ng, 1), (nw, nw), (nw, 1), (nt, nt), (nt, 1), (nt, nt), (nt, 1)):
        parts.append(buf[k:k + rows * cols].reshape(rows, cols))
        k += rows * cols
    ag, bg, aw, bw, at, bt, t_phi, t_gam = parts
    t_x = buf[k:k + nt]
    gp, gg = zoh(ag, bg, dt_s)
    wp, wg = zoh(aw, bw, dt_s)
    x_old = steady_state(t_phi, t_gam, hold_u)
    tp, tg = zoh(at, bt, dt_s)
    tx = steady_state(tp, tg, hold_u) + (t_x - x_old)
    return np.concatenate([gp.ravel(), gg.ravel(), wp.ravel(), wg.ravel(), tp.ravel(), tg.ravel(), tx])


@njit(cache=True)
def loop(s, c, plant, sens, hold, fcs, lon, lon_k, pilot, rec, est, flt, sched):
    """Fly from the state ``s`` until the next event; returns the event code."""
    x, applied, y, prm, q_t, q_cmd, q2_t, q2_v, qi = plant
    src, lagged, alpha_f, bias, sigma, period, quantum, held, ring, lat, noise = sens
    values, stamps = hold
    last_good, lo_in, hi_in, bp_lo, bp_hi, fprm = fcs
    (fl_phi, fl_gam, fl_c, fl_d, fl_x, g_phi, g_gam, g_c, g_d, g_x, t_phi, t_gam, t_c, t_d, t_x,
     w_phi, w_gam, w_c, w_d, w_x, d_phi, d_gam, d_x) = lon
    k_plant, k_shaping = lon_k
    p_nz, p_force, p_roll, p_thr, p_at = pilot
    rec_y, rec_x, rec_s, rec_e = rec
    dt, fdt, ratio, n_steps = c[C_DT], c[C_FDT], int(c[C_RATIO]), int(c[C_NSTEPS])
    warm_ns, dt_ns, k0 = int(c[C_WARM_NS]), int(c[C_DT_NS]), int(c[C_K0])
    cap = q_t.shape[0]
    sample = np.empty(len(_CH_POS) + 1)
    d = np.empty(len(_INPUT_INDEX))
    zero1 = np.zeros(1)
    have_k1 = False
    k1, f1 = np.zeros(x.shape[0]), 0
    while True:
        i = int(s[S_STEP])
        if i >= n_steps:
            return EV_DONE
        t = i * dt
        if i % ratio == 0 and s[S_PHASE] == 0.0:
            # ---- the controller frame (runner: supervisor.frame -> FlightControlSystem.step)
            now = round(t * 1e9) + warm_ns
            lim = now - int(c[C_MAXAGE_NS])
            for m in range(stamps.shape[0]):
                if stamps[m] < lim:
                    return EV_STALE
            _assemble(values, sample)
            j = int(s[S_J])
            if c[C_HAS_EST] != 0.0:                     # the AoA estimator, then the law flies its AoA
                compiled_estimator.step(sample, *est)
                sample[_ALPHA_S] = est[-1][0]
            faults = 0
            for m in range(d.shape[0]):
                v = sample[_INPUT_INDEX[m]]
                if v >= lo_in[m] and v <= hi_in[m]:
                    last_good[m] = v
                else:
                    faults |= 1 << m
                d[m] = last_good[m]
            s[S_FAULTS] = faults
            n_raw = p_force[j] / c[C_FPG] if c[C_HAS_FORCE] != 0.0 else p_nz[j]
            n_c = n_raw if math.isfinite(n_raw) else 0.0
            s[S_FRAMES] += 1.0
            n_c *= min(1.0, s[S_FRAMES] * fdt / ENGAGE_FADE_S)
            at_now = p_at[j] != 0.0
            if at_now and s[S_ATON] == 0.0:
                vr = c[C_SPEED_REF]
                s[S_AT_T0], s[S_AT_I] = s[S_THR], 0.0
                s[S_AT_VREF] = vr if (math.isfinite(vr) and vr != 0.0) else d[_VT]
                s[S_VREF] = s[S_AT_VREF]
            s[S_ATON] = 1.0 if at_now else 0.0
            # envelope protection (f16_fcs.protection.EnvelopeProtection.limit)
            vt, ps, mach, q_m, al = d[_VT], d[_PS], d[_MA], d[_Q], d[_AL]
            qbar = 0.5 * GAMMA_AIR * ps * mach * mach
            a_lim = c[C_PALIM]
            n_a = nz_at_alpha(a_lim, qbar, vt, ps, s[S_CMD], q_m, fprm, c[C_PSW], c[C_PMASS])
            n_c, active, s[S_NALIM] = limit_command(n_c, n_a, al, q_m, a_lim, c[C_PONSET], c[C_PGAIN],
                                                    c[C_PLEAD], c[C_PNZMAX], c[C_PNZMIN])
            s[S_PROT], s[S_NZLIM] = active, n_c
            # the longitudinal law (f16_fcs.longitudinal.LongitudinalLaw.step / _demand)
            if s[S_LT] - s[S_TSCHED] >= c[C_RESCHED] - 1e-9:
                _reschedule(ps, mach, vt, s, c, sched, lon, lon_k)
                s[S_TSCHED] = s[S_LT]
            y5 = d[:5].copy()
            yf = lti_output(fl_c, fl_x, fl_d, y5)
            fl_x[:] = lti_next(fl_phi, fl_x, fl_gam, y5)
            dy = np.array([yf[0] - s[S_VREF], yf[1] - c[C_ATRIM], yf[2], yf[3] - s[S_THREF],
                           yf[4] - c[C_NZTRIM]])
            nc = np.array([n_c])
            g = lti_output(g_c, g_x, g_d, nc)
            u_ff, x_r = g[0], g[1:5]
            n_t = lti_output(t_c, t_x, t_d, nc)[0]
            e = tracked_error_g(dy[4], dy[0], c[C_CV], c[C_CVLIM], n_t)
            ev = np.array([e])
            w = lti_output(w_c, w_x, w_d, ev)[0]
            u_fb = feedback_rad(dy, x_r, d_x, w_x, s[S_UI], k_plant, c[C_KED], c[C_KDD], k_shaping)
            g_x[:] = lti_next(g_phi, g_x, g_gam, nc)
            t_x[:] = lti_next(t_phi, t_x, t_gam, nc)
            w_x[:] = lti_next(w_phi, w_x, w_gam, ev)
            u = u_ff + c[C_GSCALE] * u_fb
            s[S_NCLAST] = n_c
            limited, sat, s[S_UI], applied_fb = limit_and_integrate(
                s[S_CMD], c[C_ETRIM], u, u_ff, w, s[S_UI], c[C_KI], c[C_GSCALE], c[C_DEMIN], c[C_DEMAX],
                c[C_DERATE], fdt)
            d_x[:] = lti_next(d_phi, d_x, d_gam, np.array([applied_fb]))
            s[S_CMD], s[S_SAT] = limited, 1.0 if sat else 0.0
            s[S_LT] += fdt
            # the lateral SAS (f16_fcs.lateral.LateralSas.step)
            qbar_l = 0.5 * GAMMA_AIR * ps * mach ** c[C_TWO]   # libm pow, as CPython's ** 2 (not x * x)
            kq = c[C_LQREF] / max(qbar_l, 1.0)
            kq = min(max(kq, 1.0 / c[C_LGSMAX]), c[C_LGSMAX])
            da, dr, s[S_PHIREF], s[S_RLP] = sas_step(
                s[S_PHIREF], s[S_RLP], d[_P], d[_R], d[_PHI], p_roll[j], al, d[_BE], d[_TH], kq,
                c[C_LKP], c[C_LKPHI], c[C_LKR], c[C_LWO], c[C_LKBETA], c[C_LBANK], c[C_LLIMA], c[C_LLIMR],
                fdt)
            # the throttle (f16_fcs.autothrottle.Autothrottle.step, or the pilot's)
            if s[S_ATON] != 0.0:
                s[S_THR], s[S_AT_I] = throttle_step(s[S_AT_T0], s[S_AT_I], s[S_AT_VREF], vt, c[C_AKP],
                                                    c[C_AKI], fdt)
            elif math.isfinite(p_thr[j]):
                s[S_THR] = min(max(p_thr[j], 0.0), 1.0)
            # scheduling-variable excursions (FlightControlSystem._track_excursions)
            xs = (ps, mach, c[C_XCG], c[C_WF])
            old = int(s[S_OUTMASK])
            mask = old
            for m in range(4):
                lo_b, hi_b = bp_lo[m], bp_hi[m]
                band = EXCURSION_HYSTERESIS * (hi_b - lo_b)
                if not (mask >> m) & 1 and not (lo_b <= xs[m] <= hi_b):
                    mask |= 1 << m
                elif (mask >> m) & 1 and lo_b + band <= xs[m] <= hi_b - band:
                    mask &= ~(1 << m)
            s[S_OUTMASK] = mask
            # the runner: command to the plant's transport queue, the frame's record
            hd, cnt = int(qi[0]), int(qi[1])
            if cnt >= cap or qi[3] >= cap:
                return EV_QUEUE_FULL                    # the command queue would wrap (a bug: raise)
            slot = (hd + cnt) % cap
            q_t[slot] = t + c[C_DELAY] - 1e-9
            q_cmd[slot, 0], q_cmd[slot, 1], q_cmd[slot, 2], q_cmd[slot, 3] = s[S_THR], limited, da, dr
            qi[1] = cnt + 1
            hd2, cnt2 = int(qi[2]), int(qi[3])
            slot2 = (hd2 + cnt2) % cap
            q2_t[slot2], q2_v[slot2] = t + c[C_DELAY] + c[C_EXTRA] - 1e-9, limited
            qi[3] = cnt2 + 1
            rec_y[j] = y
            rec_x[j] = x
            _assemble(_channel_values(ring, int(s[S_K]), lat), rec_s[j])
            g_out = lti_output(t_c, t_x, t_d, zero1)[0]
            r = rec_e[j]
            r[0], r[1], r[2], r[3], r[4], r[5], r[6] = t, n_raw, g_out, s[S_THR], limited, da, dr
            r[7], r[8], r[9], r[10], r[11], r[12] = faults, s[S_SAT], s[S_ATON], n_c, active, mask
            if c[C_HAS_EST] != 0.0:
                o = est[-1]                             # runner.aoa_record's order
                r[13], r[14], r[15], r[16], r[17], r[18] = o[1], o[0], o[2], o[3], o[4], o[5]
            else:
                r[13:19] = np.nan
            r[19] = 0.0
            s[S_J] = j + 1
            s[S_PHASE] = 1.0
            if mask != old:
                s[S_EV_PS], s[S_EV_MACH], s[S_MASK_OLD] = ps, mach, old
                return EV_EXCURSION
            if (j + 1) % PROGRESS_FRAMES == 0:
                return EV_PROGRESS
        # ---- the plant step (f16_plant.simulation.PlantSimulation.advance)
        u_prev0, u_prev1, u_prev2, u_prev3 = applied[0], applied[1], applied[2], applied[3]
        while qi[1] > 0 and q_t[int(qi[0])] <= t:
            hd = int(qi[0])
            de = applied[1]
            applied[:] = q_cmd[hd]
            applied[1] = de
            qi[0], qi[1] = (hd + 1) % cap, qi[1] - 1
        while qi[3] > 0 and q2_t[int(qi[2])] <= t:
            hd2 = int(qi[2])
            applied[1] = q2_v[hd2]
            qi[2], qi[3] = (hd2 + 1) % cap, qi[3] - 1
        if have_k1 and (applied[0] == u_prev0 and applied[1] == u_prev1 and applied[2] == u_prev2
                        and applied[3] == u_prev3):
            x_new, flags = rk4_step_from(x, applied, k1, f1, prm, dt, np.nan)   # controls unchanged
        else:
            k1, f1, _ = derivative(x, applied, prm, np.nan)
            x_new, flags = rk4_step_from(x, applied, k1, f1, prm, dt, np.nan)
        if flags & status.HARD:
            s[S_ABORT_T], s[S_ABORT_FLAGS] = t, flags
            return EV_ABORT
        x[:] = x_new
        s[S_FLAGS] = int(s[S_FLAGS]) | flags
        k1, f1, y_new = evaluate(x, applied, prm, np.nan)     # outputs, and the next step's k1
        y[:] = y_new
        have_k1 = True
        k = int(s[S_K]) + 1
        s[S_K] = k
        if flt[0].shape[0] == 0:
            update_channels(k, y, src, lagged, alpha_f, bias, sigma, noise[k - k0], period, quantum, held,
                            ring)
        else:
            _update_faulted(k, t + dt, y, sens, flt)
        s[S_STEP] = i + 1
        s[S_PHASE] = 0.0
        # the sensor link without faults: every fresh topic delivered now (runner.deliver)
        now = round((t + dt) * 1e9) + warm_ns
        vals = _channel_values(ring, k, lat)
        for m in range(_TOPIC_CH.shape[0]):
            first = _TOPIC_CH[m, 0]
            age = k - lat[first]
            if age >= 0 and age % period[first] == 0:
                for ch in _TOPIC_CH[m]:
                    if ch >= 0:
                        values[ch] = vals[ch]
                stamps[m] = max(stamps[m], now - lat[first] * dt_ns)


def _lon_arrays(lon) -> tuple:
    blocks = (lon.filters, lon.gen, lon.tgt, lon.w)
    out = []
    for b in blocks:
        out += [b.phi, b.gamma, b.c, b.d, b.x]
    return (*out, lon.dev.phi, lon.dev.gamma, lon.dev.x)


def _lon_constants(c: np.ndarray, lon) -> tuple:
    law, f = lon.law, lon.fields
    c[C_KED], c[C_KDD], c[C_KI] = law.k_elevator_dev, law.k_delay_dev, law.k_integral
    c[C_ATRIM], c[C_ETRIM], c[C_NZTRIM] = f["alpha_trim_rad"], f["elevator_trim_rad"], f["nz_trim_g"]
    return (np.ascontiguousarray(law.k_plant, dtype=float), np.ascontiguousarray(law.k_shaping, dtype=float))


def no_estimator() -> tuple:
    """The estimator argument of ``loop`` for a flight without the AoA estimator: never read, and of
    the numba type of a packed one (``compiled_estimator.pack``: nine vectors, the filter's two
    matrices, a vector, the read-only aero parameters, the output), so that ``loop`` has one
    specialisation. With 14 writable vectors it had a second, compiled cold on the first flight
    without the estimator (an ``f16-sweep``, a campaign) in about 50 s (measured 2026-12-23)."""
    prm = np.zeros(1)
    prm.setflags(write=False)
    return (np.zeros(compiled_estimator.N_E), np.zeros(compiled_estimator.N_K), *(np.zeros(1),) * 7,
            np.zeros((1, 1)), np.zeros((1, 1)), np.zeros(1), prm, np.zeros(6))


def fly(sim, fcs, hold, est, pilot: dict, rec: tuple, j: int, n_steps: int, warm_ns: int,
        progress=None) -> int:
    """Fly the rest of a runner flight compiled, from the plant step after the frame ``j`` - 1 the
    Python path flew (the engagement); returns the number of frames recorded. ``sim``, ``fcs``
    and ``hold`` are the runner's objects (their arrays are flown in place, their scalars synced
    back at the end); ``est`` its AoA estimator or None; ``pilot`` the runner's ``pilot_arrays``;
    ``rec`` its record arrays."""
    lon, lat, at, prot, sens = fcs.lon, fcs.lat, fcs.at, fcs.protection, sim.sensors
    st = fcs.status
    s, c = np.zeros(N_S), np.zeros(N_C)
    s[S_STEP], s[S_PHASE], s[S_J], s[S_K], s[S_FLAGS] = sim.i, 1.0, j, sens._k, sim.flags_seen
    s[S_UI], s[S_CMD], s[S_LT], s[S_TSCHED] = lon.u_i, lon.cmd, lon.t, lon._t_sched
    s[S_NCLAST], s[S_SAT], s[S_VREF], s[S_THREF] = lon.n_c_last, lon.saturated, lon.v_ref, lon.theta_ref
    s[S_PHIREF], s[S_RLP] = lat.phi_ref, lat.r_lp
    s[S_AT_T0], s[S_AT_I], s[S_AT_VREF] = at.throttle_0, at.i, at.v_ref
    s[S_THR], s[S_ATON], s[S_FRAMES] = fcs.throttle, fcs._at_on, fcs._frames_engaged
    s[S_FAULTS], s[S_PROT], s[S_NZLIM] = st.input_faults, prot.active, st.nz_cmd_limited_g
    names = [n for n, _ in VARIABLES]
    s[S_OUTMASK] = sum(1 << names.index(n) for n in st.scheduling_clamped)
    s[S_NALIM] = prot.nz_alpha_limit_g
    dt_ns = round(sim.dt_s * 1e9)
    c[C_DT], c[C_FDT], c[C_RATIO], c[C_NSTEPS] = sim.dt_s, fcs.cfg.dt_s, sim.ratio, n_steps
    c[C_WARM_NS], c[C_DT_NS], c[C_MAXAGE_NS] = warm_ns, dt_ns, round(MAX_INPUT_AGE_S * 1e9)
    c[C_DELAY], c[C_EXTRA], c[C_K0] = sim._delay, sim._extra, sens._k + 1
    c[C_RESCHED], c[C_CV] = lon.st.reschedule_s, lon.c_v
    c[C_CVLIM] = lon.st.speed_term_limit_g
    c[C_TBAND] = lon.st.trim_speed_band_mps
    c[C_GSCALE], c[C_FPG] = lon.gain_scale, lon.force_per_g
    c[C_DEMIN], c[C_DEMAX], c[C_DERATE] = lon.de_min, lon.de_max, lon.de_rate
    c[C_HAS_FORCE] = pilot["force"] is not None
    c[C_SPEED_REF] = math.nan if pilot["speed_ref_mps"] is None else pilot["speed_ref_mps"]
    g = lat.g
    c[C_LKP], c[C_LKPHI], c[C_LKR], c[C_LWO], c[C_LKBETA] = g.k_p, g.k_phi, g.k_r, g.washout_s, g.k_beta
    c[C_LBANK], c[C_LQREF], c[C_LGSMAX] = g.bank_hold_pitch_rad, g.qbar_ref_pa, g.gain_scale_max
    c[C_LLIMA], c[C_LLIMR] = g.aileron_limit_rad, g.rudder_limit_rad
    c[C_AKP], c[C_AKI] = at.g.k_p_per_mps, at.g.k_i_per_m
    p = prot.st
    c[C_PALIM], c[C_PLEAD], c[C_PONSET], c[C_PGAIN] = (p.alpha_limit_rad, p.alpha_lead_s, p.alpha_onset_rad,
                                                       p.alpha_gain_g_per_rad)
    c[C_PNZMAX], c[C_PNZMIN], c[C_PMASS], c[C_PSW] = prot.nz_max_g, prot.nz_min_g, prot.mass_kg, prot.s_m2
    c[C_XCG], c[C_WF], c[C_TWO] = lon.st.xcg, lon.st.weight_factor, 2.0
    cap = int(math.ceil((sim._delay + sim._extra) / sim.frame_s)) + 4   # commands in flight at most
    q_t, q_cmd, q2_t, q2_v = np.zeros(cap), np.zeros((cap, 4)), np.zeros(cap), np.zeros(cap)
    for k, (tq, cmd) in enumerate(sim._queue):
        q_t[k], q_cmd[k] = tq, cmd
    for k, (tq, v) in enumerate(sim._elev_queue):
        q2_t[k], q2_v[k] = tq, v
    qi = np.array([0, len(sim._queue), 0, len(sim._elev_queue)], dtype=np.int64)
    sim.applied = np.array(sim.applied, dtype=float)
    sim.y = np.array(sim.y, dtype=float)
    plant = (sim.x, sim.applied, sim.y, sim._prm, q_t, q_cmd, q2_t, q2_v, qi)
    noise = sens._rng.standard_normal((max(n_steps - sim.i, 1), len(sens._src)))
    sens_t = (sens._src, sens._lagged, sens._alpha, sens._bias, sens._sigma, sens._period, sens._q,
              sens._held, sens._ring, sens._lat, noise)
    stamps = np.array([hold.stamp_ns[t.name] for t in SENSOR_TOPICS], dtype=np.int64)
    bp = [np.asarray(fcs.schedule.breakpoints[n], dtype=float) for n in names]
    fcs.last_good = np.array(fcs.last_good, dtype=float)
    fcs_t = (fcs.last_good, fcs._lo, fcs._hi, np.array([b[0] for b in bp]), np.array([b[-1] for b in bp]),
             prot.prm)
    pil = (pilot["nz_cmd_g"], pilot["force"] if pilot["force"] is not None else pilot["nz_cmd_g"],
           pilot["roll_rate_cmd_rps"], pilot["throttle"], pilot["autothrottle"].astype(float))
    lon_k = _lon_constants(c, lon)
    n_rec = rec[0].shape[0]
    c[C_HAS_EST] = est is not None
    if est is not None:
        e_s, e_k, e_arrays = compiled_estimator.pack(est)
        est_t = (e_s, e_k, *e_arrays, np.zeros(6))
    else:
        est_t = no_estimator()
    flt = _fault_arrays(sens, n_steps - sim.i, sens._k + 1)
    sched = _schedule_arrays(fcs.schedule, lon)
    c[C_TAU] = lon.law.delay_s
    c[C_CDISC] = cdisc.AVAILABLE
    lon_t = _lon_arrays(lon)
    while True:
        ev = loop(s, c, plant, sens_t, (hold.values, stamps), fcs_t, lon_t, lon_k, pil, rec, est_t, flt,
                  sched)
        if ev == EV_EXCURSION:
            st.scheduling_clamped = [n for i, n in enumerate(names) if int(s[S_MASK_OLD]) >> i & 1]
            fcs._track_excursions((float(s[S_EV_PS]), float(s[S_EV_MACH]), lon.st.xcg, lon.st.weight_factor))
            if st.schedule_out_of_range != int(s[S_OUTMASK]):
                raise RuntimeError("compiled loop: excursion bits differ from the FCS's")
        elif ev == EV_PROGRESS:
            if progress is not None:
                progress(s[S_J] / n_rec)
        elif ev == EV_ABORT:
            sim.aborted = f"t = {s[S_ABORT_T]:.2f} s: {status.describe(int(s[S_ABORT_FLAGS]))}"
            break
        elif ev == EV_STALE:
            raise RuntimeError("compiled loop: a sensor topic went stale without a transport fault")
        elif ev == EV_QUEUE_FULL:
            raise RuntimeError("compiled loop: more commands in transport than its queue holds")
        else:
            break
    # the objects' scalars as the Python path leaves them
    sim.i, sim.flags_seen, sens._k = int(s[S_STEP]), int(s[S_FLAGS]), int(s[S_K])
    sim._queue.clear()
    sim._elev_queue.clear()
    lon.u_i, lon.cmd = float(s[S_UI]), float(s[S_CMD])
    lon.t, lon.n_c_last = float(s[S_LT]), float(s[S_NCLAST])
    lon.saturated, lon.v_ref = bool(s[S_SAT]), float(s[S_VREF])
    lat.phi_ref, lat.r_lp = float(s[S_PHIREF]), float(s[S_RLP])
    at.throttle_0, at.i, at.v_ref = float(s[S_AT_T0]), float(s[S_AT_I]), float(s[S_AT_VREF])
    fcs.throttle, fcs._at_on, fcs._frames_engaged = float(s[S_THR]), bool(s[S_ATON]), int(s[S_FRAMES])
    st.input_faults, prot.active, st.nz_cmd_limited_g = int(s[S_FAULTS]), int(s[S_PROT]), float(s[S_NZLIM])
    prot.nz_alpha_limit_g = float(s[S_NALIM])
    for m, t in enumerate(SENSOR_TOPICS):
        hold.stamp_ns[t.name] = int(stamps[m])
    if est is not None:
        compiled_estimator.unpack(est, est_t[0], est_t[2:9])
    for m, f in enumerate(sens.faults):
        if flt[6][m]:
            sens._stuck[id(f)] = float(flt[5][m])
    return int(s[S_J])


def _schedule_arrays(gs, lon) -> tuple:
    """The schedule's table for ``_reschedule``: (table, breakpoints, their lengths, offsets of
    the fields it reads, a work vector, generator numerator columns)."""
    gs.at(1.0, 0.5, 0.3, 1.0)                               # builds the flat table once
    offsets, k = {}, 0
    for name, shp in gs._layout:
        offsets[name] = k
        k += int(np.prod(shp)) if shp else 1
    names = ("k_plant", "k_elevator_dev", "k_delay_dev", "k_shaping", "k_integral", "shaping_num",
             "shaping_den", "generator_num", "generator_den", "model_omega_rad_s", "model_zeta",
             "alpha_trim_rad", "elevator_trim_rad", "nz_trim_g")
    gen_cols = int(np.asarray(lon.law.generator_num).shape[1])
    den_len, sh_shape = np.asarray(lon.law.generator_den).shape[0], np.asarray(lon.law.shaping_num).shape
    if den_len != gen_cols or sh_shape != (4,):
        raise ValueError("compiled loop: the schedule's filter shapes are not the ones it flies")
    return (gs._flat, gs._axes_flat, gs._axis_len, np.array([offsets[n] for n in names], dtype=np.int64),
            np.zeros(k), gen_cols)


def _fault_arrays(sens, n_updates: int, k0: int) -> tuple:
    """The sensor faults as arrays (``_update_faulted``) with the fault-noise draws they will use,
    taken from the suite's fault generator in the order the Python path draws them."""
    from f16_plant.sensors import FAULT_KINDS

    fs = sens.faults
    stuck_val = np.array([sens._stuck.get(id(f), np.nan) for f in fs], dtype=float)
    n_noise = sum(f.kind == "noise" for f in fs)
    fnoise = sens._fault_rng.standard_normal(max(1, n_updates * n_noise))
    return (np.array(sens._fault_ch, dtype=np.int64),
            np.array([FAULT_KINDS.index(f.kind) for f in fs], dtype=np.int64),
            np.array([f.start_s for f in fs], dtype=float), np.array([f.duration_s for f in fs], dtype=float),
            np.array([f.value for f in fs], dtype=float), stuck_val,
            np.array([id(f) in sens._stuck for f in fs], dtype=np.int64), fnoise, np.array([0.0, k0]))
