"""Lateral-directional stability augmentation: stability-axis roll-rate command with bank hold,
yaw damper, gains scheduled with dynamic pressure.

With p_s = p cos(alpha) + r sin(alpha) and r_s = r cos(alpha) - p sin(alpha), the roll and yaw
rates about the stability axes (Stevens & Lewis, Aircraft Control and Simulation, sec. 4.5; the
F-16 FLCS rolls about the stability axis for the same reason: a body-axis roll at 25 deg AoA
turns alpha into sideslip, and a body-axis yaw damper opposes the yaw rate r = p_s sin(alpha) a
velocity-vector roll needs):

    aileron = k(qbar) [K_p (p_s - p_cmd) + K_phi (phi - phi_ref)],   phi_ref' = p_cmd
    rudder  = k(qbar) (K_r r_w - K_beta beta),   r_w = r_s through the washout tau s / (tau s + 1)

phi_ref integrates the pilot's roll-rate command (held where the pilot leaves it, wings level
when engaged within 5 deg of it), so a roll-in and an equal roll-out come back to wings level.
Above ``bank_hold_pitch_rad`` of pitch attitude (60 deg) the bank angle is ill-conditioned (it
flips by 180 deg through the vertical), so phi_ref follows phi and the bank term rests; below it
again the law holds the bank it has. Without this a full-aft pull at M 0.58 went through the
vertical and the leveller commanded full aileron to undo a 171 deg "bank" (beta 9.4 deg).
The sideslip term adds directional stiffness where the F-16's own Cn_beta fades (high AoA, low
qbar): without it the 0.6 rad/s roll-out of a low-energy 4 g turn (alpha 17-20 deg, 60 m/s)
reached 8.2 deg of sideslip; with K_beta 1.0 it stays under 5 deg (issue 11 sweep).
k(qbar) = qbar_ref / qbar, limited to [1 / gain_scale_max, gain_scale_max], keeps the loop gain
(control power ~ qbar) near the one the gains were chosen for at qbar_ref (15 000 ft / 500 ft/s:
a 5 rad/s roll subsidence and a 2 rad/s bank loop). Without it, at 58 m/s in a low-energy turn
(qbar 1.8 kPa, 1/5 of the reference) the bank loop slowed to a 5 s time constant and 17 deg of
bank was left 8 s after the roll-out (issue 11). Signs: in the TP-1538 / Stevens-Lewis
convention positive aileron and rudder give negative roll and yaw acceleration, so positive gains
damp. ``test_law`` checks the closed loop (actuators, 80 ms Pade) is stable over the envelope.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit


@dataclass(frozen=True)
class LateralGains:
    k_p: float = 0.2            # rad of aileron per rad/s of stability-axis roll-rate error
    k_phi: float = 0.15         # rad of aileron per rad of bank error
    k_r: float = 0.5            # rad of rudder per rad/s of washed-out stability-axis yaw rate
    washout_s: float = 1.0
    k_beta: float = 1.0         # rad of rudder per rad of sideslip (directional stiffness)
    bank_hold_pitch_rad: float = math.radians(60.0)  # above |theta| this the bank is not held
    qbar_ref_pa: float = 8955.0  # 15 000 ft / 500 ft/s, where k(qbar) = 1
    gain_scale_max: float = 4.0
    aileron_limit_rad: float = math.radians(21.5)
    rudder_limit_rad: float = math.radians(30.0)

    def scale(self, qbar_pa: float) -> float:
        """k(qbar) of the module docstring (1)."""
        k = self.qbar_ref_pa / max(qbar_pa, 1.0)
        return min(max(k, 1.0 / self.gain_scale_max), self.gain_scale_max)


class LateralSas:
    def __init__(self, gains: LateralGains = LateralGains(), dt_s: float = 0.01):
        self.g, self.dt = gains, dt_s
        self.phi_ref = 0.0
        self.r_lp = math.nan

    def engage(self, phi_rad: float, r_rps: float, p_rps: float = 0.0, alpha_rad: float = 0.0) -> None:
        """Start at the measured bank (rad), rates (rad/s) and AoA (rad)."""
        self.phi_ref = 0.0 if abs(phi_rad) < math.radians(5) else phi_rad
        self.r_lp = r_rps * math.cos(alpha_rad) - p_rps * math.sin(alpha_rad)

    def step(self, p_rps: float, r_rps: float, phi_rad: float, p_cmd_rps: float = 0.0, *,
             alpha_rad: float = 0.0, beta_rad: float = 0.0, theta_rad: float = 0.0,
             qbar_pa: float | None = None) -> tuple[float, float]:
        """(aileron, rudder) commands in rad, limited to the surface travel. ``p_cmd_rps``: the
        stability-axis roll-rate command; ``qbar_pa`` None flies the reference gains."""
        g = self.g
        k = 1.0 if qbar_pa is None else g.scale(qbar_pa)
        da, dr, self.phi_ref, self.r_lp = sas_step(
            self.phi_ref, self.r_lp, p_rps, r_rps, phi_rad, p_cmd_rps, alpha_rad, beta_rad, theta_rad, k,
            g.k_p, g.k_phi, g.k_r, g.washout_s, g.k_beta, g.bank_hold_pitch_rad,
            g.aileron_limit_rad, g.rudder_limit_rad, self.dt)
        return da, dr


@njit(cache=True)
def sas_step(phi_ref_rad: float, r_lp_rps: float, p_rps: float, r_rps: float, phi_rad: float,
             p_cmd_rps: float, alpha_rad: float, beta_rad: float, theta_rad: float, k: float,
             k_p: float, k_phi: float, k_r: float, washout_s: float, k_beta: float,
             bank_hold_pitch_rad: float, aileron_limit_rad: float, rudder_limit_rad: float,
             dt_s: float) -> tuple[float, float, float, float]:
    """One frame of the module docstring's law: (aileron rad, rudder rad, next phi_ref rad,
    next washout state rad/s). ``k`` is k(qbar); the gains are ``LateralGains``' fields. The one
    implementation, for ``LateralSas.step`` and the compiled loop (``f16_sim.compiled_loop``)."""
    ca, sa = math.cos(alpha_rad), math.sin(alpha_rad)
    p_s, r_s = p_rps * ca + r_rps * sa, r_rps * ca - p_rps * sa
    phi_ref_rad += p_cmd_rps * dt_s
    if abs(theta_rad) > bank_hold_pitch_rad:
        phi_ref_rad = phi_rad
    da = k * (k_p * (p_s - p_cmd_rps) + k_phi * (phi_rad - phi_ref_rad))
    r_w = r_s - r_lp_rps
    r_lp_rps += dt_s / washout_s * r_w
    dr = k * (k_r * r_w - k_beta * beta_rad)
    da = min(max(da, -aileron_limit_rad), aileron_limit_rad)
    dr = min(max(dr, -rudder_limit_rad), rudder_limit_rad)
    return da, dr, phi_ref_rad, r_lp_rps
