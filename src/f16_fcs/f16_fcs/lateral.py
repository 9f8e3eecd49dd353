"""Lateral-directional stability augmentation: roll-rate command with wings leveller, yaw damper.

aileron = K_p (p - p_cmd) + K_phi (phi - phi_ref), phi_ref' = p_cmd (held at 0 when p_cmd = 0:
a wings leveller); rudder = K_r r_w with r_w the yaw rate through a washout 1 - 1/(tau s + 1), so a
steady turn is not opposed. Signs: in the TP-1538 / Stevens-Lewis convention positive aileron and
rudder give negative roll and yaw acceleration (dp/d(aileron) = -26.5 1/s^2, dr/d(rudder) = -2.3
1/s^2 at 15 000 ft / 500 ft/s), so positive gains damp. Fixed gains, chosen for a 5 rad/s roll
subsidence and a 2 rad/s bank loop at mid dynamic pressure; ``test_lateral`` checks the closed
loop (actuators, 80 ms Pade) is stable over the design grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class LateralGains:
    k_p: float = 0.2            # rad of aileron per rad/s of roll-rate error
    k_phi: float = 0.15         # rad of aileron per rad of bank error
    k_r: float = 0.5            # rad of rudder per rad/s of washed-out yaw rate
    washout_s: float = 1.0
    aileron_limit_rad: float = math.radians(21.5)
    rudder_limit_rad: float = math.radians(30.0)


class LateralSas:
    def __init__(self, gains: LateralGains = LateralGains(), dt_s: float = 0.01):
        self.g, self.dt = gains, dt_s
        self.phi_ref = 0.0
        self.r_lp = math.nan

    def engage(self, phi_rad: float, r_rps: float) -> None:
        self.phi_ref, self.r_lp = 0.0 if abs(phi_rad) < math.radians(5) else phi_rad, r_rps

    def step(self, p_rps: float, r_rps: float, phi_rad: float, p_cmd_rps: float = 0.0
             ) -> tuple[float, float]:
        """(aileron, rudder) commands in rad, limited to the surface travel."""
        g = self.g
        self.phi_ref += p_cmd_rps * self.dt
        da = g.k_p * (p_rps - p_cmd_rps) + g.k_phi * (phi_rad - self.phi_ref)
        r_w = r_rps - self.r_lp
        self.r_lp += self.dt / g.washout_s * r_w
        dr = g.k_r * r_w
        lim_a, lim_r = g.aileron_limit_rad, g.rudder_limit_rad
        return min(max(da, -lim_a), lim_a), min(max(dr, -lim_r), lim_r)
