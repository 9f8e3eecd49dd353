"""The F-16 plant: wiring of atmosphere, actuators, LEF, engine, aerodynamics and rigid body.

This is the only module that calls several blocks (the block diagram, in execution order:
air data -> actuators and LEF -> engine -> aero coefficients -> forces and moments -> rigid
body -> measured outputs). The compiled kernels (``evaluate``, ``rk4_step``, ``rk4_batch``,
``simulate_open_loop``) take the packed ``AircraftParams``; :class:`F16Plant` is the Python
face: it validates, raises :class:`~f16_plant.status.EnvelopeError` on hard status bits and
returns named results.

``thrust_n`` (N, along x_b): ``None`` flies the engine; a number bypasses it (the power state
is frozen) so the rigid body and aerodynamics can be checked alone, as in Russell 2003.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from f16_plant import status
from f16_plant.actuators import first_order, lef_command, lef_filter
from f16_plant.aero import coefficients
from f16_plant.atmosphere import atmosphere, gravity
from f16_plant.engine import power_rate, tgear, thrust
from f16_plant.eom import rigid_body_derivative
from f16_plant.frames import euler_from_quat, wind_angles
from f16_plant.params import (
    P_ACC_X,
    P_ACC_Y,
    P_ACC_Z,
    P_ATMOS,
    P_CBAR_M,
    P_DA_K,
    P_DA_MAX,
    P_DA_MIN,
    P_DA_RATE,
    P_DE_K,
    P_DE_MAX,
    P_DE_MIN,
    P_DE_RATE,
    P_DR_K,
    P_DR_MAX,
    P_DR_MIN,
    P_DR_RATE,
    P_G_CONST,
    P_GRAVITY,
    P_LEF_K,
    P_LEF_MAX,
    P_LEF_MIN,
    P_LEF_RATE,
    P_MASS_KG,
    P_S_M2,
    P_SPAN_M,
    AircraftParams,
    nominal,
)
from f16_plant.state import N_CONTROL, N_STATE, STATE_NAMES
from f16_plant.units import G0_MPS2

RAD2DEG = 180.0 / math.pi
MACH_DATABASE_MAX = 0.6
DT_MIN_S, DT_MAX_S = 1.0e-3, 20.0e-3

OUTPUT_NAMES = ("vt_mps", "alpha_rad", "beta_rad", "mach", "qbar_pa", "ps_pa", "alt_m",
                "p_rps", "q_rps", "r_rps", "phi_rad", "theta_rad", "psi_rad",
                "fx_acc_mps2", "fy_acc_mps2", "fz_acc_mps2", "nx_g", "ny_g", "nz_g",
                "thrust_n", "lef_cmd_rad", "gravity_mps2", "elevator_pos_rad", "lef_pos_rad")
N_OUTPUT = len(OUTPUT_NAMES)
IY = {n: i for i, n in enumerate(OUTPUT_NAMES)}


@njit(cache=True)
def evaluate(x, u, prm, thrust_override_n):
    """State derivative, status flags and measured outputs: (xdot[19], flags, y[N_OUTPUT]).

    ``thrust_override_n`` NaN flies the engine; a finite value is the thrust (N) instead.
    Outputs (OUTPUT_NAMES): specific force at the accelerometer (body axes, m/s^2),
    f_acc = F/m + omega_dot x r + omega x (omega x r); n = f / g0, nz positive up (1 in level
    flight).
    """
    return _evaluate(x, u, prm, thrust_override_n, True)


@njit(cache=True)
def derivative(x, u, prm, thrust_override_n):
    """``evaluate`` without the measured outputs (y is zeros): the same xdot and flags, for the
    integrator's inner stages."""
    return _evaluate(x, u, prm, thrust_override_n, False)


@njit(cache=True)
def _evaluate(x, u, prm, thrust_override_n, outputs):
    xdot = np.zeros(N_STATE)
    y = np.zeros(N_OUTPUT)
    flags = 0
    for i in range(N_STATE):
        if not math.isfinite(x[i]):
            flags |= status.NONFINITE
    for i in range(N_CONTROL):
        if not math.isfinite(u[i]):
            flags |= status.NONFINITE
    if flags:
        return xdot, flags, y
    h_m = -x[2]
    _, ps, rho, a_mps, ok = atmosphere(h_m, int(prm[P_ATMOS]))
    if not ok:
        flags |= status.ALTITUDE_OUT
    vt, alpha, beta = wind_angles(x[3:6])
    if not vt >= status.MIN_AIRSPEED_MPS:
        flags |= status.AIRSPEED_LOW
    if flags:
        return xdot, flags, y
    g = gravity(h_m, int(prm[P_GRAVITY]), prm[P_G_CONST])
    mach = vt / a_mps
    if mach > MACH_DATABASE_MAX:
        flags |= status.MACH_ABOVE_DATABASE
    qbar = 0.5 * rho * vt * vt

    # actuators and LEF
    throttle = u[0]
    if throttle < 0.0 or throttle > 1.0:
        flags |= status.THROTTLE_CLAMPED
        throttle = min(max(throttle, 0.0), 1.0)
    xdot[14] = first_order(x[14], u[1], prm[P_DE_MIN], prm[P_DE_MAX], prm[P_DE_RATE], prm[P_DE_K])
    xdot[15] = first_order(x[15], u[2], prm[P_DA_MIN], prm[P_DA_MAX], prm[P_DA_RATE], prm[P_DA_K])
    xdot[16] = first_order(x[16], u[3], prm[P_DR_MIN], prm[P_DR_MAX], prm[P_DR_RATE], prm[P_DR_K])
    alpha_f, xdot[18] = lef_filter(alpha, x[18], prm)
    lef_cmd = lef_command(alpha_f, qbar / ps, prm)
    xdot[17] = first_order(x[17], lef_cmd, prm[P_LEF_MIN], prm[P_LEF_MAX], prm[P_LEF_RATE],
                           prm[P_LEF_K])

    # engine
    if math.isnan(thrust_override_n):
        xdot[13] = power_rate(x[13], tgear(throttle))
        thrust_n, eflags = thrust(x[13], h_m, mach)
        flags |= eflags
    else:
        thrust_n = thrust_override_n

    # aerodynamics
    cx, cy, cz, cl, cm, cn, aflags = coefficients(
        alpha * RAD2DEG, beta * RAD2DEG, x[14] * RAD2DEG, x[15] * RAD2DEG, x[16] * RAD2DEG,
        x[17] * RAD2DEG, x[10], x[11], x[12], vt, prm)
    flags |= aflags
    if flags & status.HARD:
        return xdot, flags, y
    qs = qbar * prm[P_S_M2]
    force = np.array([qs * cx + thrust_n, qs * cy, qs * cz])
    moment = np.array([qs * prm[P_SPAN_M] * cl, qs * prm[P_CBAR_M] * cm, qs * prm[P_SPAN_M] * cn])
    rb, wdot = rigid_body_derivative(x, force, moment, g, prm)
    xdot[0:13] = rb

    if outputs:                                  # measured outputs
        w = x[10:13]
        r = np.array([prm[P_ACC_X], prm[P_ACC_Y], prm[P_ACC_Z]])
        f_acc = force / prm[P_MASS_KG] + np.cross(wdot, r) + np.cross(w, np.cross(w, r))
        phi, theta, psi = euler_from_quat(x[6:10] / math.sqrt(np.sum(x[6:10] ** 2)))
        y[0], y[1], y[2], y[3], y[4], y[5], y[6] = vt, alpha, beta, mach, qbar, ps, h_m
        y[7], y[8], y[9] = w[0], w[1], w[2]
        y[10], y[11], y[12] = phi, theta, psi
        y[13], y[14], y[15] = f_acc[0], f_acc[1], f_acc[2]
        y[16], y[17], y[18] = f_acc[0] / G0_MPS2, f_acc[1] / G0_MPS2, -f_acc[2] / G0_MPS2
        y[19], y[20], y[21] = thrust_n, lef_cmd, g
        y[22], y[23] = x[14], x[17]              # surface positions (position transducers)
    for i in range(N_STATE):
        if not math.isfinite(xdot[i]):
            flags |= status.NONFINITE
    return xdot, flags, y


@njit(cache=True)
def rk4_step(x, u, prm, dt_s, thrust_override_n):
    """One classical RK4 step with the controls held; quaternion renormalised after the step.
    Returns (x_new, flags); on a hard status bit x is returned unchanged."""
    k1, f1, _ = derivative(x, u, prm, thrust_override_n)
    return rk4_step_from(x, u, k1, f1, prm, dt_s, thrust_override_n)


@njit(cache=True)
def rk4_step_from(x, u, k1, f1, prm, dt_s, thrust_override_n):
    """``rk4_step`` given its first stage k1, f1 = evaluate(x, u)[:2] (the closed loop has it from
    the outputs of the previous step when the controls did not change: the same bits, one
    evaluation fewer)."""
    if f1 & status.HARD:
        return x.copy(), f1
    k2, f2, _ = derivative(x + 0.5 * dt_s * k1, u, prm, thrust_override_n)
    if f2 & status.HARD:
        return x.copy(), f1 | f2
    k3, f3, _ = derivative(x + 0.5 * dt_s * k2, u, prm, thrust_override_n)
    if f3 & status.HARD:
        return x.copy(), f1 | f2 | f3
    k4, f4, _ = derivative(x + dt_s * k3, u, prm, thrust_override_n)
    flags = f1 | f2 | f3 | f4
    if flags & status.HARD:
        return x.copy(), flags
    xn = x + (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    xn[6:10] /= math.sqrt(np.sum(xn[6:10] ** 2))
    return xn, flags


@njit(cache=True)
def rk4_batch(xs, us, prm, dt_s, thrust_override_n):
    """RK4 step of N aircraft at once: xs (N, 19), us (N, 4) -> (xs_new, flags[N])."""
    n = xs.shape[0]
    out = np.empty_like(xs)
    flags = np.zeros(n, dtype=np.int64)
    for i in range(n):
        out[i], flags[i] = rk4_step(xs[i], us[i], prm, dt_s, thrust_override_n)
    return out, flags


@njit(cache=True)
def simulate_open_loop(x0, us, prm, dt_s, thrust_override_n):
    """Fly the command sequence us (n, 4), one row per step: (xs[n+1], ys[n+1], flags, n_done).
    Stops at the first hard status bit (n_done < n)."""
    n = us.shape[0]
    xs = np.zeros((n + 1, N_STATE))
    ys = np.zeros((n + 1, N_OUTPUT))
    xs[0] = x0
    all_flags = 0
    for k in range(n + 1):
        uk = us[min(k, n - 1)]
        _, f, ys[k] = evaluate(xs[k], uk, prm, thrust_override_n)
        all_flags |= f
        if f & status.HARD or k == n:
            return xs, ys, all_flags, k
        xs[k + 1], f = rk4_step(xs[k], uk, prm, dt_s, thrust_override_n)
        all_flags |= f
        if f & status.HARD:
            return xs, ys, all_flags, k
    return xs, ys, all_flags, n


@dataclass(frozen=True)
class Outputs:
    """Measured outputs (SI, rad; body axes FRD). ``flags``: status bits (soft ones only)."""

    vt_mps: float
    alpha_rad: float
    beta_rad: float
    mach: float
    qbar_pa: float
    ps_pa: float
    alt_m: float
    p_rps: float
    q_rps: float
    r_rps: float
    phi_rad: float
    theta_rad: float
    psi_rad: float
    fx_acc_mps2: float
    fy_acc_mps2: float
    fz_acc_mps2: float
    nx_g: float
    ny_g: float
    nz_g: float
    thrust_n: float
    lef_cmd_rad: float
    gravity_mps2: float
    elevator_pos_rad: float
    lef_pos_rad: float
    flags: int


@dataclass(frozen=True)
class TimeHistory:
    """Open-loop run: t (s), states x (n, 19), outputs y (n, N_OUTPUT), union of flags."""

    t_s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    flags: int

    def output(self, name: str) -> np.ndarray:
        return self.y[:, IY[name]]

    def state(self, name: str) -> np.ndarray:
        return self.x[:, STATE_NAMES.index(name)]


def _vector(v, n: int, name: str) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.shape != (n,):
        raise ValueError(f"{name}: expected shape ({n},), found {a.shape}")
    return a


def _describe_state(x: np.ndarray) -> str:
    with np.errstate(all="ignore"):
        vt, alpha, beta = wind_angles(x[3:6]) if np.all(np.isfinite(x[3:6])) else (np.nan,) * 3
    return (f"V={vt:.2f} m/s, alpha={math.degrees(alpha):.2f} deg, "
            f"beta={math.degrees(beta):.2f} deg, h={-x[2]:.1f} m, "
            f"elevator={math.degrees(x[14]):.2f} deg")


class F16Plant:
    """Python face of the plant kernels for one parameter set (see module docstring)."""

    def __init__(self, params: AircraftParams | None = None):
        self.params = params if params is not None else nominal()
        self._p = self.params.packed

    @staticmethod
    def _thrust(thrust_n: float | None) -> float:
        if thrust_n is None:
            return math.nan
        if not math.isfinite(thrust_n):
            raise status.EnvelopeError(status.NONFINITE, f"thrust_n={thrust_n!r}")
        return float(thrust_n)

    def _check(self, flags: int, x: np.ndarray) -> int:
        if flags & status.HARD:
            raise status.EnvelopeError(flags, _describe_state(x))
        return int(flags)

    def derivative(self, x, u, *, thrust_n: float | None = None) -> np.ndarray:
        """dx/dt (19) at state ``x`` (19) and controls ``u`` (4)."""
        x, u = _vector(x, N_STATE, "x"), _vector(u, N_CONTROL, "u")
        xdot, flags, _ = evaluate(x, u, self._p, self._thrust(thrust_n))
        self._check(flags, x)
        return xdot

    def outputs(self, x, u, *, thrust_n: float | None = None) -> Outputs:
        """Measured outputs at state ``x`` and controls ``u``."""
        x, u = _vector(x, N_STATE, "x"), _vector(u, N_CONTROL, "u")
        _, flags, y = evaluate(x, u, self._p, self._thrust(thrust_n))
        self._check(flags, x)
        return Outputs(*(float(v) for v in y), flags=int(flags))

    @staticmethod
    def _dt(dt_s: float) -> float:
        if not DT_MIN_S <= dt_s <= DT_MAX_S:
            raise ValueError(f"dt_s={dt_s!r} outside [{DT_MIN_S}, {DT_MAX_S}] s")
        return float(dt_s)

    def step(self, x, u, dt_s: float, *, thrust_n: float | None = None) -> tuple[np.ndarray, int]:
        """One RK4 step of ``dt_s`` (1..20 ms): (x_new, flags)."""
        x, u = _vector(x, N_STATE, "x"), _vector(u, N_CONTROL, "u")
        xn, flags = rk4_step(x, u, self._p, self._dt(dt_s), self._thrust(thrust_n))
        return xn, self._check(flags, x)

    def step_batch(self, xs, us, dt_s: float, *, thrust_n: float | None = None):
        """RK4 step of N aircraft: xs (N, 19), us (N, 4) -> (xs_new, flags[N]). Rows that hit a
        hard status bit are returned unchanged with their flags (no exception: one bad
        aircraft must not stop a batch)."""
        xs = np.ascontiguousarray(xs, dtype=float)
        us = np.ascontiguousarray(us, dtype=float)
        if xs.ndim != 2 or xs.shape[1] != N_STATE or us.shape != (xs.shape[0], N_CONTROL):
            raise ValueError(f"xs, us: expected (N, {N_STATE}) and (N, {N_CONTROL}), found "
                             f"{xs.shape} and {us.shape}")
        return rk4_batch(xs, us, self._p, self._dt(dt_s), self._thrust(thrust_n))

    def simulate(self, x0, us, dt_s: float, *, thrust_n: float | None = None) -> TimeHistory:
        """Fly commands ``us`` (n, 4), one row per step of ``dt_s``; raises on leaving the
        envelope (message names the time and the state)."""
        x0 = _vector(x0, N_STATE, "x0")
        us = np.ascontiguousarray(us, dtype=float)
        if us.ndim != 2 or us.shape[1] != N_CONTROL or us.shape[0] < 1:
            raise ValueError(f"us: expected (n, {N_CONTROL}), found {us.shape}")
        xs, ys, flags, k = simulate_open_loop(x0, us, self._p, self._dt(dt_s),
                                              self._thrust(thrust_n))
        if flags & status.HARD:
            raise status.EnvelopeError(flags, f"at t={k * dt_s:.3f} s: {_describe_state(xs[k])}")
        t = np.arange(us.shape[0] + 1) * dt_s
        return TimeHistory(t, xs, ys, np.vstack([us, us[-1:]]), int(flags))
