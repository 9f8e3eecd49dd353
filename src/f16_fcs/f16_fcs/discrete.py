"""Discrete-time blocks of the flight computer: an LTI block with zero-order-hold discretisation
that keeps its state when its matrices are rescheduled, and the sensor input filters."""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg
from numba import njit


def zoh(a: np.ndarray, b: np.ndarray, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation: (Phi, Gamma) = blocks of expm([[A, B], [0, 0]] dt)."""
    n, m = a.shape[0], b.shape[1]
    blk = np.zeros((n + m, n + m))          # [[A, B], [0, 0]], built without np.block's overhead
    blk[:n, :n] = a
    blk[:n, n:] = b
    e = scipy.linalg.expm(blk * dt_s)
    return np.ascontiguousarray(e[:n, :n]), np.ascontiguousarray(e[:n, n:])


def steady_state(phi: np.ndarray, gamma: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The equilibrium x = Phi x + Gamma u of a constant input u (``DiscreteLti.steady``; the
    compiled loop calls it too, so both reschedule with the same bits)."""
    return np.linalg.solve(np.eye(phi.shape[0]) - phi, gamma @ np.atleast_1d(np.asarray(u, float)))


class DiscreteLti:
    """x_{k+1} = Phi x_k + Gamma u_k, y_k = C x_k + D u_k, from continuous (A, B, C, D).

    ``reschedule`` replaces the matrices and keeps x, or, given the input ``hold_u`` that is
    being applied, keeps x's distance from the equilibrium of that input: x_new = x_ss,new(u) +
    (x - x_ss,old(u)). For the command generator this is what keeps its target on the command
    during a sustained input while the coefficients move (keeping x itself let the target drift
    15-20 % below a sustained command, because a canonical state's equilibrium depends on the
    coefficients); the transient part is carried over unchanged."""

    def __init__(self, a, b, c, d, dt_s: float):
        self.dt_s = float(dt_s)
        self.x = np.zeros(np.asarray(a).shape[0])
        self.reschedule(a, b, c, d)

    def reschedule(self, a, b, c, d, *, hold_u=None) -> None:
        a, b = np.atleast_2d(np.asarray(a, float)), np.asarray(b, float).reshape(len(a), -1)
        x_ss_old = self.steady(hold_u) if hold_u is not None else None
        self.phi, self.gamma = zoh(a, b, self.dt_s)
        self.c = np.ascontiguousarray(np.atleast_2d(np.asarray(c, float)))
        self.d = np.ascontiguousarray(np.atleast_2d(np.asarray(d, float)))
        if self.x.shape[0] != a.shape[0]:
            raise ValueError(f"rescheduled block has {a.shape[0]} states, had {self.x.shape[0]}")
        if x_ss_old is not None:
            self.x = self.steady(hold_u) + (self.x - x_ss_old)

    def steady(self, u) -> np.ndarray:
        """The equilibrium state of a constant input u."""
        return steady_state(self.phi, self.gamma, u)

    def output(self, u: np.ndarray) -> np.ndarray:
        """y_k for the input vector u (shape (m,))."""
        return lti_output(self.c, self.x, self.d, np.asarray(u, dtype=float))

    def advance(self, u: np.ndarray) -> None:
        self.x = lti_next(self.phi, self.x, self.gamma, np.asarray(u, dtype=float))

    def set_steady(self, u) -> None:
        """Put the block at the equilibrium of a constant input (for initialisation)."""
        self.x = self.steady(u)


@njit(cache=True)
def lti_output(c, x, d, u):
    """C x + D u: the one implementation of a block's output, shared by ``DiscreteLti`` and the
    compiled closed loop (``f16_sim.compiled_loop``) so both give the same bits."""
    if x.shape[0] == 0:
        return d @ u
    return c @ x + d @ u


@njit(cache=True)
def lti_next(phi, x, gamma, u):
    """Phi x + Gamma u, the next state (shared like ``lti_output``)."""
    if x.shape[0] == 0:
        return x.copy()
    return phi @ x + gamma @ u


def filter_matrices(kind: str, bandwidth_rad_s: float, zeta: float):
    """(A, B, C, D) of the analysis model's sensor block, unit static gain."""
    w = bandwidth_rad_s
    if kind == "none":
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    if kind == "first_order":
        return np.array([[-w]]), np.array([[w]]), np.array([[1.0]]), np.zeros((1, 1))
    if kind == "second_order":
        return (np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]]), np.array([[0.0], [w * w]]),
                np.array([[1.0, 0.0]]), np.zeros((1, 1)))
    raise ValueError(f"input filter kind must be none, first_order or second_order, got {kind!r}")


def input_filters(specs: list[tuple[str, float, float]], dt_s: float) -> DiscreteLti:
    """All input filters as one block-diagonal discrete block (one product per frame)."""
    mats = [filter_matrices(*s) for s in specs]
    return DiscreteLti(*(scipy.linalg.block_diag(*[m[i] for m in mats]) for i in range(4)), dt_s)


@njit(cache=True)
def rate_limit(previous: float, command: float, lo: float, hi: float, rate: float, dt_s: float) -> float:
    """Position- and rate-limited command (the controller's copy of the actuator limits);
    compiled, so the Python law and the compiled loop share it."""
    step = rate * dt_s
    return min(max(command, lo, previous - step), hi, previous + step) if math.isfinite(command) else previous


@njit(cache=True)
def trim_mach(mach: float, v_mps: float, v_ref_mps: float, band_mps: float) -> float:
    """The Mach at which the longitudinal law takes its trims (alpha, elevator): that of the
    speed V_t = V - b tanh((V - V_ref) / b), b = ``band_mps``, at the measured condition,
    M V_t / V (the speed of sound from the measured pair). dV_t/dV is zero at V_ref, so for
    small speed changes the trims do not move with the airspeed and the flown law is the
    cleared one; well beyond b they follow the airspeed, b behind. b = 0: the measured Mach;
    the measured Mach too where the ratio is not defined. Compiled, so the Python law and the
    compiled loop share it."""
    if v_mps > 0.0 and math.isfinite(v_ref_mps) and v_ref_mps > 0.0 and band_mps > 0.0:
        return mach * (v_mps - band_mps * math.tanh((v_mps - v_ref_mps) / band_mps)) / v_mps
    return mach
