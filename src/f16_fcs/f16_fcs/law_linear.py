"""The EMF longitudinal control law at one design point, as data and as a linear system.

Measured deviations from trim y = [V m/s, alpha rad, q rad/s, theta rad, Nz g], pilot command
n_c (g, incremental normal load factor), output u (elevator command deviation, rad).

Command path (explicit model following, two degrees of freedom), one stable SIMO filter of n_c,
the command generator (Broussard's command-generator tracker in transfer-function form):
    n_t   = P(s) M(s) n_c     target Nz: M(s) = w_m^2 / (s^2 + 2 zeta_m w_m s + w_m^2), the
                              desired short-period response; P the 1st-order Pade of the delay
    u_ff  = M(s) / G_e(s) n_c  feed-forward, G_e = (Nz + c_V V) / elevator command
                              (actuator + longitudinal plant, no delay)
    x_r   = P(s) G_x(s) u_ff   reference states (V, alpha, q, theta): where the aircraft goes when
                              it flies u_ff, computed as N_x P M / N_e so the open-loop poles
                              (unstable at aft CG) cancel analytically and never appear
so Nz_r + c_V V_r = n_t. Right-half-plane zeros of G_e, if any, are reflected (x_r is then
approximate), so the generator is stable: its poles are M's, G_e's zeros and the Pade pole.
Feedback (the LQRy gain K of ``synthesis`` on the deviations from the reference model):
    e     = Nz + c_V V - n_t,    w = W(s) e,   x_I' = w
    u     = u_ff - K_p (y[:4] - x_r) - K_a d_a - K_d d_d - K_w x_w - K_I x_I
    d_d'  = (2/tau)(u - u_ff - d_d),   d_a' = w_a (2 d_d - (u - u_ff) - d_a)
d_a, d_d are the synthesis model's elevator and Pade states measured from the reference
model's, i.e. driven by the feedback part of u. With the plant equal to the model the
feedback sees nothing and Nz follows M(s) delayed by the loop; the feedback only fights model
error and disturbances, so its gain can stay low enough for the 80 ms delay (design-reference.md
sec. 0 lesson 2, sec. 2.7, sec. 3.4).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from f16_fcs import compiled_schedule
from f16_fcs.schedule import MEASUREMENTS

FEEDBACK_STATES = ("elevator_dev_rad", "delay_dev", "w1", "w2", "w3", "integral")


def realise_matrices(num, den) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C, D) of the controllable-canonical realisation of ``scipy.signal.tf2ss`` (the one
    the schedule's gains on filter states refer to), built directly: for den = [1, a1..an] and
    num padded to n + 1 columns, A has first row -a and ones below the diagonal, B = e1,
    D = num[:, 0], C = num[:, 1:] - D a. The flight computer rebuilds it several times a second;
    ``test_law_linear`` checks it equals tf2ss. The arithmetic is ``compiled_schedule.realise``,
    which the compiled loop calls too."""
    den = np.ascontiguousarray(den, dtype=float)
    num = np.atleast_2d(np.asarray(num, dtype=float))
    n = len(den) - 1
    if num.shape[1] > n + 1:
        if np.any(num[:, :num.shape[1] - n - 1]):
            raise ValueError("improper transfer function: numerator degree above denominator degree")
        num = num[:, num.shape[1] - n - 1:]
    if n == 0:
        full = np.hstack([np.zeros((num.shape[0], 1 - num.shape[1])), num]) / 1.0
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((num.shape[0], 0)), full[:, :1]
    return compiled_schedule.realise(np.ascontiguousarray(num), den)


@dataclass(frozen=True)
class LawPoint:
    """Every number the control law needs at one design point (SI, g for load factor).

    Filters are stored as transfer-function coefficients (highest power first) and realised
    with ``scipy.signal.tf2ss``; the gains on filter states refer to that realisation."""

    k_plant: np.ndarray          # (4,) rad per (m/s, rad, rad/s, rad)
    k_elevator_dev: float        # rad/rad
    k_delay_dev: float           # rad per unit Pade state
    k_shaping: np.ndarray        # (3,) rad per unit W state
    k_integral: float            # rad per (g s)
    shaping_num: np.ndarray      # (4,) W(s)
    shaping_den: np.ndarray      # (4,)
    generator_num: np.ndarray    # (6, n) rows GENERATOR_OUTPUTS per g of command
    generator_den: np.ndarray    # (n,) monic
    speed_term_g_per_mps: float
    delay_s: float
    actuator_bandwidth_rad_s: float
    model_omega_rad_s: float
    model_zeta: float

    @classmethod
    def from_schedule(cls, fields: dict, constants: dict) -> LawPoint:
        """The law at a flight condition from ``GainSchedule.at`` and the schedule's constants."""
        names = [f.name for f in dataclasses.fields(cls)]
        kw = {n: fields[n] for n in names if n in fields}
        kw.update({n: constants[n] for n in names if n in constants})
        return cls(**kw)


@dataclass(frozen=True)
class Controller:
    """x_c' = A x_c + B_y y + B_r n_c ;  u = C x_c + D_y y + D_r n_c (u: elevator command, rad)."""

    a: np.ndarray
    b_y: np.ndarray
    b_r: np.ndarray
    c: np.ndarray
    d_y: np.ndarray
    d_r: np.ndarray
    state_names: tuple[str, ...]

    def feedback_part(self) -> Controller:
        """The states reachable from the measurements (the command generator removed): the
        same transfer from y to u, better conditioned for frequency responses."""
        keep = [i for i, n in enumerate(self.state_names) if not n.startswith("generator")]
        ix = np.ix_(keep, keep)
        return Controller(self.a[ix], self.b_y[keep], self.b_r[keep], self.c[:, keep], self.d_y,
                          self.d_r, tuple(self.state_names[i] for i in keep))


def target_filter_tf(p: LawPoint) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of the target n_t / n_c = P(s) M(s) alone: the generator's last row with its
    N_e factors cancelled. Its coefficients depend on the command model and the delay only, so
    the flight computer realises it on its own and its target does not move when the plant-
    dependent rows are re-interpolated."""
    num, den = compiled_schedule.target_filter(p.model_omega_rad_s, p.model_zeta, p.delay_s)
    return num[0], den


def linear_controller(p: LawPoint) -> Controller:
    """The law of the module docstring as one LTI system."""
    ag, bg, cg, dg = realise_matrices(p.generator_num, p.generator_den)
    aw, bw, cw, dw = realise_matrices(p.shaping_num, p.shaping_den)
    at, bt, ct, dt = realise_matrices(*target_filter_tf(p))
    ngen, nw, nt = ag.shape[0], aw.shape[0], at.shape[0]
    names = (tuple(f"generator{i + 1}" for i in range(ngen))
             + tuple(f"generator_target{i + 1}" for i in range(nt)) + FEEDBACK_STATES)
    n, ny = len(names), len(MEASUREMENTS)
    G = slice(0, ngen)
    T = slice(ngen, ngen + nt)
    ngen += nt                              # the command path: generator + target filter
    da, dd = ngen, ngen + 1
    W = slice(ngen + 2, ngen + 2 + nw)
    xi = ngen + 2 + nw
    tau, wa = p.delay_s, p.actuator_bandwidth_rad_s
    cols = n + ny + 1                       # rows below are over [x_c, y, n_c]

    def out(i: int) -> np.ndarray:          # generator output i as a row
        r = np.zeros(cols)
        r[G], r[-1] = cg[i], dg[i, 0]
        return r

    u_ff = out(0)
    n_t = np.zeros(cols)                    # the target from its own filter P M (as flown)
    n_t[T], n_t[-1] = ct[0], dt[0, 0]
    e = -n_t
    e[n + 4] += 1.0
    e[n + 0] += p.speed_term_g_per_mps
    u = u_ff.copy()
    u[n:n + 4] -= p.k_plant
    for j in range(4):
        u += p.k_plant[j] * out(1 + j)      # - K_p (y - x_r)
    u[da] -= p.k_elevator_dev
    u[dd] -= p.k_delay_dev
    u[W] -= p.k_shaping
    u[xi] -= p.k_integral
    u_fb = u - u_ff
    rows = np.zeros((n, cols))
    rows[G, G], rows[G, -1] = ag, bg[:, 0]
    rows[T, T], rows[T, -1] = at, bt[:, 0]
    # feedback part: delay and actuator deviation models, shaping filter, integral
    rows[dd] = 2.0 / tau * u_fb
    rows[dd, dd] -= 2.0 / tau
    rows[da] = -wa * u_fb
    rows[da, da] -= wa
    rows[da, dd] += 2.0 * wa
    rows[W] = np.outer(bw[:, 0], e)
    rows[W, W] += aw
    w_out = dw[0, 0] * e
    w_out[W] += cw[0]
    rows[xi] = w_out
    return Controller(rows[:, :n], rows[:, n:n + ny], rows[:, -1:], u[None, :n], u[None, n:n + ny],
                      u[None, -1:], names)
