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

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from f16_fcs.schedule import GENERATOR_OUTPUTS, MEASUREMENTS  # noqa: F401  (the contract's names)

from f16_design.handling import TargetZeros
from f16_design.synthesis import (
    SL_ACT,
    SL_I,
    SL_PADE,
    SL_PLANT,
    SL_W,
    PlantModel,
    SynthesisModel,
    realise_matrices,
    shaping_filter_tf,
)

FEEDBACK_STATES = ("elevator_dev_rad", "delay_dev", "w1", "w2", "w3", "integral")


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


def _plant_with_actuator(plant: PlantModel, wa: float):
    a = np.zeros((5, 5))
    a[:4, :4], a[:4, 4], a[4, 4] = plant.a, plant.b[:, 0], -wa
    b = np.zeros((5, 1))
    b[4, 0] = wa
    return a, b


def command_generator(plant: PlantModel, *, omega: float, zeta: float, speed_term_g_per_mps: float,
                      delay_s: float, actuator_bandwidth_rad_s: float, slow_zeta_min: float = 0.08
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(num (6 x n), den (n,), moved zeros) of the command generator of the module docstring.

    Zeros of G_e in the right half-plane are reflected; slow ones (|z| < 0.3 rad/s, the
    speed / flight-path pair an Nz-plus-speed law leaves, zeta ~ 0.01-0.1) with damping below
    ``slow_zeta_min`` get that damping at the same frequency, so the desired response has no
    lightly damped phugoid; the feedback integral absorbs the slow mismatch."""
    a, b = _plant_with_actuator(plant, actuator_bandwidth_rad_s)
    c = np.zeros((5, 5))
    c[:4, :4] = np.eye(4)
    c[4, :4] = plant.c_nz[0]
    c[4, 0] += speed_term_g_per_mps
    c[4, 4] = plant.d_nz
    den = np.real(np.poly(a))                                       # common open-loop den D(s)
    # numerator of c_i (sI - A)^-1 b: det(sI - A + b c_i) - det(sI - A) (as scipy's ss2tf);
    # both are monic, so the leading coefficient is exactly zero and is dropped
    nums = np.array([(np.real(np.poly(a - b @ c[i:i + 1])) - den)[1:] for i in range(5)])
    nums[np.abs(nums) < 1e-12 * np.abs(nums).max(axis=1, keepdims=True)] = 0.0   # round-off
    n_e = np.trim_zeros(nums[4], "f")
    z = np.roots(n_e)
    z_mp = np.where(z.real > 0, -z.real + 0j + 1j * z.imag, z)
    slow = (np.abs(z_mp) < 0.3) & (np.abs(z_mp.imag) > 1e-12) & (-z_mp.real < slow_zeta_min * np.abs(z_mp))
    wz = np.abs(z_mp[slow])
    z_mp[slow] = -slow_zeta_min * wz + 1j * np.sign(z_mp[slow].imag) * wz * math.sqrt(1 - slow_zeta_min ** 2)
    bad = z[(z.real > 0) | slow]
    n_e_mp = np.real(np.poly(z_mp)) * n_e[0]
    n_e_mp *= np.polyval(n_e, 0.0) / np.polyval(n_e_mp, 0.0)      # same static gain and sign
    w2 = omega * omega
    m_den = np.array([1.0, 2 * zeta * omega, w2])
    p_num, p_den = np.array([-delay_s / 2, 1.0]), np.array([delay_s / 2, 1.0])
    g_den = np.polymul(np.polymul(m_den, n_e_mp), p_den)
    rows = [w2 * np.polymul(den, p_den)]                            # u_ff = M D / N_e
    rows += [w2 * np.polymul(nums[i], p_num) for i in range(4)]     # x_r = N_x P M / N_e
    rows += [w2 * np.polymul(n_e_mp, p_num)]                        # n_t = P M
    n = len(g_den)
    num = np.array([np.concatenate([np.zeros(n - len(r)), r]) for r in rows])
    return num / g_den[0], g_den / g_den[0], bad


def law_point(model: SynthesisModel, k: np.ndarray, plant: PlantModel, *, command_model: TargetZeros,
              speed_term_g_per_mps: float,
              delay_s: float, actuator_bandwidth_rad_s: float, filter_pole_ratio: float,
              generator_slow_zeta_min: float = 0.08) -> LawPoint:
    """Collect the law's numbers from the synthesis model, its LQRy gain and the plant; the
    command model M takes (omega, zeta) of ``command_model`` (the handling-quality target), the
    shaping filter the synthesis model's target zeros (the tuning knob)."""
    k = np.asarray(k, dtype=float).ravel()
    w_num, w_den = shaping_filter_tf(model.zeros, filter_pole_ratio)
    cm = command_model
    g_num, g_den, _ = command_generator(plant, omega=cm.omega_rad_s, zeta=cm.zeta,
                                        speed_term_g_per_mps=speed_term_g_per_mps, delay_s=delay_s,
                                        actuator_bandwidth_rad_s=actuator_bandwidth_rad_s,
                                        slow_zeta_min=generator_slow_zeta_min)
    return LawPoint(k[SL_PLANT].copy(), float(k[SL_ACT][0]), float(k[SL_PADE][0]), k[SL_W].copy(),
                    float(k[SL_I][0]), w_num, w_den, g_num, g_den, speed_term_g_per_mps, delay_s,
                    actuator_bandwidth_rad_s, cm.omega_rad_s, cm.zeta)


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

    def ss(self, *, with_command: bool = False) -> ct.StateSpace:
        b = np.hstack([self.b_y, self.b_r]) if with_command else self.b_y
        d = np.hstack([self.d_y, self.d_r]) if with_command else self.d_y
        inputs = list(MEASUREMENTS) + (["nz_cmd_g"] if with_command else [])
        return ct.ss(self.a, b, self.c, d, states=list(self.state_names), inputs=inputs,
                     outputs=["elevator_cmd_rad"], name="emf_controller")


def linear_controller(p: LawPoint) -> Controller:
    """The law of the module docstring as one LTI system."""
    ag, bg, cg, dg = realise_matrices(p.generator_num, p.generator_den)
    aw, bw, cw, dw = realise_matrices(p.shaping_num, p.shaping_den)
    ngen, nw = ag.shape[0], aw.shape[0]
    names = tuple(f"generator{i + 1}" for i in range(ngen)) + FEEDBACK_STATES
    n, ny = len(names), len(MEASUREMENTS)
    G = slice(0, ngen)
    da, dd = ngen, ngen + 1
    W = slice(ngen + 2, ngen + 2 + nw)
    xi = ngen + 2 + nw
    tau, wa = p.delay_s, p.actuator_bandwidth_rad_s
    cols = n + ny + 1                       # rows below are over [x_c, y, n_c]

    def out(i: int) -> np.ndarray:          # generator output i as a row
        r = np.zeros(cols)
        r[G], r[-1] = cg[i], dg[i, 0]
        return r

    u_ff, n_t = out(0), out(5)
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


def model_step_response(p: LawPoint, t_s: np.ndarray) -> np.ndarray:
    """Desired Nz (g) for a 1-g step: M(s) delayed by tau (the ideal the feedback defends)."""
    wm, zm = p.model_omega_rad_s, p.model_zeta
    m = ct.tf([wm * wm], [1.0, 2 * zm * wm, wm * wm])
    _, y = ct.step_response(m, t_s)
    return np.interp(t_s - p.delay_s, t_s, y, left=0.0)

