"""Autothrottle: airspeed hold by a PI law on throttle, with clamping anti-windup.

throttle = throttle_0 + K_p (V_ref - V) + I,  I' = K_i (V_ref - V) unless the throttle is at a
stop and the error pushes further. Gains for a speed loop of about 0.1 rad/s on the F-16 engine
(first-order power lag 0.5-1 s): K_p = 0.02 per m/s (2 % throttle per m/s), K_i = 0.002 per m s.
"""

from __future__ import annotations

from dataclasses import dataclass

from numba import njit


@dataclass(frozen=True)
class AutothrottleGains:
    k_p_per_mps: float = 0.02
    k_i_per_m: float = 0.002


class Autothrottle:
    def __init__(self, gains: AutothrottleGains = AutothrottleGains(), dt_s: float = 0.01):
        self.g, self.dt = gains, dt_s
        self.throttle_0 = 0.0
        self.i = 0.0
        self.v_ref = 0.0

    def engage(self, throttle: float, v_ref_mps: float) -> None:
        self.throttle_0, self.i, self.v_ref = throttle, 0.0, v_ref_mps

    def step(self, v_mps: float) -> float:
        """Throttle command (0-1) at the measured airspeed ``v_mps`` (m/s)."""
        cmd, self.i = throttle_step(self.throttle_0, self.i, self.v_ref, v_mps, self.g.k_p_per_mps,
                                    self.g.k_i_per_m, self.dt)
        return cmd


@njit(cache=True)
def throttle_step(throttle_0: float, i: float, v_ref_mps: float, v_mps: float, k_p_per_mps: float,
                  k_i_per_m: float, dt_s: float) -> tuple[float, float]:
    """(throttle command 0-1, next integral state) of the module docstring's law; the one
    implementation, for ``Autothrottle.step`` and the compiled loop (``f16_sim.compiled_loop``)."""
    err = v_ref_mps - v_mps
    demand = throttle_0 + k_p_per_mps * err + i
    cmd = min(max(demand, 0.0), 1.0)
    if cmd == demand or (cmd > demand) == (err > 0):
        i += dt_s * k_i_per_m * err
    return cmd, i
