"""Design side of the control law: the command generator and the LawPoint of one design.

The law itself (its equations, ``LawPoint``, the LTI realisation ``linear_controller``) is
defined in ``f16_fcs.law_linear``, the package that flies it; this module computes the numbers
of one point from the synthesis model, its LQRy gain and the plant.
"""

from __future__ import annotations

import functools
import math

import control as ct
import numpy as np
from f16_fcs.law_linear import FEEDBACK_STATES, Controller, LawPoint, linear_controller  # noqa: F401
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
    shaping_filter_tf,
)


def _plant_with_actuator(plant: PlantModel, wa: float):
    a = np.zeros((5, 5))
    a[:4, :4], a[:4, 4], a[4, 4] = plant.a, plant.b[:, 0], -wa
    b = np.zeros((5, 1))
    b[4, 0] = wa
    return a, b


class SlowLagError(ValueError):
    """No lag shaping places the slow generator pair left of the required decay (``slow_lag``)."""


def slow_lag(q: np.ndarray, decay_min: float, omega: float) -> tuple[float, float]:
    """(p, d) of the lag shaping of a slow factor q(s) = s^2 + q1 s + q0 of the command generator:
    its poles are the roots of q(s)(s + p) + d s, all at or left of -``decay_min`` (1/s), and
    the reference follows the command model through R(s) = q(s)(s + p) / (q(s)(s + p) + d s):
    R(0) = 1, and 1 - R's step response starts as d t^2 / 2, against (b1 - q1) t when the pair is
    only re-damped (q1 -> b1, ``slow_zeta_min``). d is the smallest that places the poles, over
    p in 0.5-4 times the pair's frequency ``omega``; (p, 0) if q's roots are already left of
    -decay_min. Measured at 3 379 m / M 0.46 (the pair at -0.0018 +- 0.026j): 1 - R at 5 / 8 s
    0.0056 / 0.014 against 0.046 / 0.072 re-damped to zeta 0.25."""
    return _slow_lag(float(q[1]), float(q[2]), float(decay_min), float(omega))


@functools.lru_cache(maxsize=4096)
def _slow_lag(q1: float, q0: float, decay_min: float, omega: float) -> tuple[float, float]:
    q = np.array([1.0, q1, q0])
    if np.roots(q).real.max() <= -decay_min:
        return 2.0 * omega, 0.0
    ds = np.geomspace(1e-7, 1.0, 36)
    best = None
    for p in np.geomspace(0.5, 4.0, 13) * omega:
        base = np.polymul(q, [1.0, p])

        def placed(x: float, base=base) -> bool:
            return np.roots(base + np.array([0.0, 0.0, x, 0.0])).real.max() <= -decay_min

        for sign in (1.0, -1.0):
            i = next((k for k, d in enumerate(ds) if placed(sign * d)), None)
            if i is None:
                continue
            lo, hi = (ds[i - 1] if i else 0.0), ds[i]       # smallest |d| that places, by bisection
            for _ in range(20):
                mid = 0.5 * (lo + hi)
                lo, hi = (lo, mid) if placed(sign * mid) else (mid, hi)
            if best is None or hi < abs(best[1]):
                best = (float(p), float(sign * hi))
    if best is None:
        raise SlowLagError(f"no lag shaping places the slow generator pair {np.roots(q)} left of "
                         f"-{decay_min} 1/s")
    return best


def command_generator(plant: PlantModel, *, omega: float, zeta: float, speed_term_g_per_mps: float,
                      delay_s: float, actuator_bandwidth_rad_s: float,
                      slow_zeta_min: float, slow_decay_min: float = 0.0
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(num (6 x n), den (n,), moved zeros) of the command generator (``f16_fcs.law_linear``).

    G_e = (Nz + c_V V) / elevator command of the full (V, alpha, q, theta) model with the
    actuator; its zeros are generator poles. Right-half-plane zeros are reflected; slow ones
    (|z| < 0.3 rad/s: the speed / flight-path pair an Nz-plus-speed law leaves, near 0.02 rad/s
    with zeta 0.01-0.1) get damping ``slow_zeta_min`` at the same frequency if they have less,
    so the desired response has no lightly damped phugoid; the feedback integral absorbs the
    slow mismatch.

    Measured (issue 11, ``design.yaml``): with zeta 0.08 the slow pair stayed near -0.002 1/s
    and missed the -0.005 1/s command-path requirement at 200 of 300 clearance points; 0.25 puts
    every generator pole left of -0.006 1/s and costs about 0.024 g of Nz 5 s after a 1 g step
    at 15 000 ft / 500 ft/s. Not adopted: a constant-speed short-period generator (0.13-0.27 g
    of phugoid-band error after a release), zeta 0.7 (-0.16 g at 5 s)."""
    if slow_decay_min > 0.0:
        return _lag_generator(plant, omega=omega, zeta=zeta, speed_term_g_per_mps=speed_term_g_per_mps,
                              delay_s=delay_s, actuator_bandwidth_rad_s=actuator_bandwidth_rad_s,
                              decay_min=slow_decay_min)
    den, nums = _open_loop_polys(plant, speed_term_g_per_mps, actuator_bandwidth_rad_s)
    n_e = np.trim_zeros(nums[4], "f")
    z = np.roots(n_e)
    z_mp = np.where(z.real > 0, -z.real + 0j + 1j * z.imag, z)
    slow = (np.abs(z_mp) < 0.3) & (np.abs(z_mp.imag) > 1e-12) & (-z_mp.real < slow_zeta_min * np.abs(z_mp))
    wz = np.abs(z_mp[slow])
    z_mp[slow] = -slow_zeta_min * wz + 1j * np.sign(z_mp[slow].imag) * wz * math.sqrt(1 - slow_zeta_min ** 2)
    bad = z[(z.real > 0) | slow]
    n_e_mp = np.real(np.poly(z_mp)) * n_e[0]
    n_e_mp *= np.polyval(n_e, 0.0) / np.polyval(n_e_mp, 0.0)      # same static gain and sign
    return (*_assemble(den, nums, n_e_mp, np.array([1.0]), omega, zeta, delay_s), bad)


def _open_loop_polys(plant: PlantModel, speed_term_g_per_mps: float, wa: float):
    """(D, numerators of V, alpha, q, theta and Nz + c_V V) over the elevator command of the
    plant with the actuator, highest power first."""
    a, b = _plant_with_actuator(plant, wa)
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
    return den, nums


def _assemble(den, nums, n_e_mp, lag, omega: float, zeta: float, delay_s: float):
    """(num, den) of the generator that inverts ``n_e_mp`` (in place of N_e) over ``lag``:
    u_ff = M D lag / N_e', x_r = P M N_x lag / N_e', n_t = P M."""
    w2 = omega * omega
    m_den = np.array([1.0, 2 * zeta * omega, w2])
    p_num, p_den = np.array([-delay_s / 2, 1.0]), np.array([delay_s / 2, 1.0])
    g_den = np.polymul(np.polymul(m_den, n_e_mp), p_den)
    rows = [w2 * np.polymul(np.polymul(den, lag), p_den)]          # u_ff
    rows += [w2 * np.polymul(np.polymul(nums[i], lag), p_num) for i in range(4)]   # V, alpha, q, theta
    rows += [w2 * np.polymul(n_e_mp, p_num)]                       # n_t = P M
    n = len(g_den)
    num = np.array([np.concatenate([np.zeros(n - len(r)), r]) for r in rows])
    return num / g_den[0], g_den / g_den[0]


def _lag_generator(plant: PlantModel, *, omega: float, zeta: float, speed_term_g_per_mps: float,
                   delay_s: float, actuator_bandwidth_rad_s: float, decay_min: float):
    """``command_generator`` with the slow pair of G_e's zeros kept and lag-shaped (``slow_lag``):
    G_e = N_e / D with N_e = N_f q, the generator inverts N_f (right-half-plane zeros reflected)
    and replaces q by q (s + p) + d s over a numerator factor (s + p)."""
    den, nums = _open_loop_polys(plant, speed_term_g_per_mps, actuator_bandwidth_rad_s)
    n_e = np.trim_zeros(nums[4], "f")
    z = np.roots(n_e)
    pair = (np.abs(z) < 0.3) & (np.abs(z.imag) > 1e-12)
    if pair.sum() not in (0, 2):
        raise ValueError(f"expected one slow complex pair of zeros of (Nz + c_V V)/elevator, got {z[pair]}")
    fast = z[~pair]
    fast_mp = np.where(fast.real > 0, -fast.real + 1j * fast.imag, fast)
    bad = fast[fast.real > 0]
    q = np.real(np.poly(z[pair])) if pair.any() else np.array([1.0])
    if pair.any():
        p, d = slow_lag(q, decay_min, float(np.abs(z[pair][0])))
        lag, q3 = np.array([1.0, p]), np.polymul(q, [1.0, p]) + np.array([0.0, 0.0, d, 0.0])
    else:                                  # no slow pair: the factor cancels (same structure)
        lag = q3 = np.array([1.0, 0.05])
    n_f = np.real(np.poly(fast))
    n_f_mp = np.real(np.poly(fast_mp))
    n_f_mp *= np.polyval(n_f, 0.0) / np.polyval(n_f_mp, 0.0)
    lead = n_e[0]                                                   # N_e = lead * n_f * q
    n_e_mp = lead * np.polymul(n_f_mp, q3)                          # replaces N_e (same static gain)
    return (*_assemble(den, nums, n_e_mp, lag, omega, zeta, delay_s), bad)


def law_point(model: SynthesisModel, k: np.ndarray, plant: PlantModel, *, command_model: TargetZeros,
              speed_term_g_per_mps: float,
              delay_s: float, actuator_bandwidth_rad_s: float, filter_pole_ratio: float,
              generator_slow_zeta_min: float, generator_slow_decay_min_per_s: float = 0.0) -> LawPoint:
    """Collect the law's numbers from the synthesis model, its LQRy gain and the plant; the
    command model M takes (omega, zeta) of ``command_model`` (the handling-quality target), the
    shaping filter the synthesis model's target zeros (the tuning knob)."""
    k = np.asarray(k, dtype=float).ravel()
    w_num, w_den = shaping_filter_tf(model.zeros, filter_pole_ratio)
    cm = command_model
    g_num, g_den, _ = command_generator(plant, omega=cm.omega_rad_s, zeta=cm.zeta,
                                        speed_term_g_per_mps=speed_term_g_per_mps, delay_s=delay_s,
                                        actuator_bandwidth_rad_s=actuator_bandwidth_rad_s,
                                        slow_zeta_min=generator_slow_zeta_min,
                                        slow_decay_min=generator_slow_decay_min_per_s)
    return LawPoint(k[SL_PLANT].copy(), float(k[SL_ACT][0]), float(k[SL_PADE][0]), k[SL_W].copy(),
                    float(k[SL_I][0]), w_num, w_den, g_num, g_den, speed_term_g_per_mps, delay_s,
                    actuator_bandwidth_rad_s, cm.omega_rad_s, cm.zeta)


def model_step_response(p: LawPoint, t_s: np.ndarray) -> np.ndarray:
    """Desired Nz (g) for a 1-g step: M(s) delayed by tau (the ideal the feedback defends)."""
    wm, zm = p.model_omega_rad_s, p.model_zeta
    m = ct.tf([wm * wm], [1.0, 2 * zm * wm, wm * wm])
    _, y = ct.step_response(m, t_s)
    return np.interp(t_s - p.delay_s, t_s, y, left=0.0)

