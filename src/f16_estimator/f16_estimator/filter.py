"""Complementary filter of the model AoA with the integrated kinematic AoA rate
(design-reference.md sec. 6.3), discretised exactly for inputs held over a frame.

First order:  alpha_hat' = alpha_dot_kin + (alpha_m - alpha_hat) / tau
    alpha_hat = F alpha_m + (1 - F) alpha_kin,  F(s) = 1 / (tau s + 1).
Second order (removes a constant rate bias): alpha_hat' = alpha_dot_kin + k1 e + b, b' = k2 e,
    e = alpha_m - alpha_hat, k1 = 2 zeta w, k2 = w^2; F(s) = (k1 s + k2) / (s^2 + k1 s + k2).
In both the weights on alpha_m and on (1/s) alpha_dot_kin add to one, so a consistent pair of
inputs is passed through unchanged.

Blending constant: with white errors of densities N_m on alpha_m and N_r on alpha_dot_kin, the
first-order filter is the steady-state Kalman filter for tau = N_m / N_r
(``blend_time_constant``); the second order uses w = 1 / tau, zeta = 0.7.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg
from numba import njit


def blend_time_constant(model_density: float, rate_density: float) -> float:
    """tau (s) = N_m / N_r for densities in rad/sqrt(Hz) and rad/s/sqrt(Hz)."""
    if not (model_density > 0 and rate_density > 0):
        raise ValueError("noise densities must be positive")
    return model_density / rate_density


@njit(cache=True)
def filter_next(phi, x, gamma, alpha_model, alpha_rate):
    """The next filter state Phi x + Gamma [alpha_m, alpha_dot_kin] (compiled: the Python filter
    and the compiled closed loop share the product, so both give the same bits)."""
    return phi @ x + gamma @ np.array([alpha_model, alpha_rate])


class ComplementaryFilter:
    def __init__(self, tau_s: float, dt_s: float, *, order: int = 2, zeta: float = 0.7):
        if order not in (1, 2):
            raise ValueError(f"order must be 1 or 2, got {order}")
        if not (tau_s > 0 and dt_s > 0):
            raise ValueError("tau_s and dt_s must be positive")
        self.order, self.tau, self.dt = order, tau_s, dt_s
        w = 1.0 / tau_s
        if order == 1:
            a = np.array([[-w]])
            b = np.array([[w, 1.0]])                     # inputs [alpha_m, alpha_dot_kin]
        else:
            k1, k2 = 2 * zeta * w, w * w
            a = np.array([[-k1, 1.0], [-k2, 0.0]])       # states [alpha_hat, bias]
            b = np.array([[k1, 1.0], [k2, 0.0]])
        n = a.shape[0]
        e = scipy.linalg.expm(np.block([[a, b], [np.zeros((2, n + 2))]]) * dt_s)
        self.phi, self.gamma = np.ascontiguousarray(e[:n, :n]), np.ascontiguousarray(e[:n, n:])
        self.x = np.zeros(n)
        self.initialised = False

    def reset(self, alpha: float) -> None:
        self.x[:] = 0.0
        self.x[0] = alpha
        self.initialised = True

    @property
    def alpha(self) -> float:
        return float(self.x[0])

    @property
    def bias(self) -> float:
        """Estimated rate bias (rad/s) to add to alpha_dot_kin (second order; 0 for first)."""
        return float(self.x[1]) if self.order == 2 else 0.0

    def step(self, alpha_model: float, alpha_rate: float) -> float:
        """Advance one frame; a non-finite model AoA is skipped (the filter coasts on the rate).
        The filter starts at the first finite model AoA (NaN until then)."""
        if not self.initialised:
            if not math.isfinite(alpha_model):
                return math.nan
            self.reset(alpha_model)
            return self.alpha
        if not math.isfinite(alpha_model):
            x = self.x.copy()
            x[0] += self.dt * (alpha_rate + self.bias)
            self.x = x
        else:
            self.x = filter_next(self.phi, self.x, self.gamma, float(alpha_model), float(alpha_rate))
        return self.alpha
