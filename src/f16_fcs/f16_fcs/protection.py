"""Envelope protection of the pitch axis: the AoA limiter and the g limiter, acting on the pilot's
Nz command before the EMF command generator (design-reference.md sec. 5b; NASA TP-1538 and
Stevens & Lewis describe the F-16 FLCS blending a g command with an AoA limit near 25 deg and
+9 / -3 g command limits).

The F-16's own AoA limiter feeds alpha back into the command with a high gain; with the 80 ms
loop delay of this EMF law such a loop (about 45 g/rad against n/alpha of 5-30 g/rad) would
cross over near 15 rad/s and go unstable. Here the limit is a *command* limit from the on-board
aerodynamic model instead (the TP-1538 database of ``f16_plant``, as the AoA estimator uses):

    Nz_alpha_lim = -qbar S C_Z(alpha_lim, beta 0, elevator, LEF(alpha_lim), q) / (m g0)

the load factor the aircraft makes at the AoA limit at the present dynamic pressure, lowered by
alpha_gain (alpha + T_lead q - (alpha_lim - onset)) when that is positive: the model's error near
stall and the entry overshoot, with pitch rate as the lead (the F-16 FLCS limiter also feeds
alpha and q). Measured in the low-energy 4 g turn at 1.5 / 6.1 / 9.1 km: peak alpha 27.0-27.2 deg
with 5.7 g/rad and no lead; 26.2 / 25.1 / 25.1 deg with 11.5 g/rad and T_lead 0.3 s. The pilot's
command increment is clipped to Nz_alpha_lim - 1 and to the g limits, scaled for weight above
the design weight (n_max W = constant): n_max = 9 g * min(1, W_design / W), n_min = -3 g * min(1,
W_design / W). The law flies the increment over its trim reading nz_trim (0.93-1.0 g,
``f16_fcs.longitudinal``), so the total it commands is up to 1 - nz_trim below these limits
(conservative). Below the onset (alpha + T_lead q < alpha_lim - onset; with the shipped onset 0,
below the limit itself) the limit moves only with qbar, elevator and q (slow, or inside the
command path), not with the measured alpha, so it adds no fast feedback path and leaves the
margins of the analysis model unchanged. Past the onset the alpha term is a feedback of alpha
and q into the command (the shipped alpha_gain 11.5 g/rad), active only there and not in the
analysis model; the turn and full-aft flights are its evidence. The integral sees the limited
command as its reference, so anti-windup stays as it is. As speed decays in a sustained pull the
limit falls with qbar, which keeps alpha at the limit in a low-energy turn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from f16_plant.actuators import lef_command
from f16_plant.aero import coefficients
from f16_plant.atmosphere import GAMMA_AIR
from f16_plant.params import AircraftParams
from f16_plant.units import DEG, G0_MPS2
from numba import njit

AOA_LIMIT, G_MAX, G_MIN = 1, 2, 4          # bits of ``ProtectionState.active``


@dataclass(frozen=True)
class ProtectionSettings:
    """Limits (SI, radians): AoA limit, total load-factor limits at the design weight and that
    weight (limits scale with design / actual weight above it); the AoA term's gain (g/rad), onset
    below the limit (rad) and pitch-rate lead (s)."""

    alpha_limit_rad: float = 25.0 * DEG
    nz_max_g: float = 9.0
    nz_min_g: float = -3.0
    design_weight_factor: float = 1.0
    alpha_gain_g_per_rad: float = 0.0
    alpha_onset_rad: float = 0.0
    alpha_lead_s: float = 0.0

    def __post_init__(self):
        if not 5 * DEG <= self.alpha_limit_rad <= 40 * DEG:
            raise ValueError(f"alpha_limit_rad must be 5..40 deg, got {self.alpha_limit_rad / DEG:.3g} deg")
        if not (1.0 < self.nz_max_g <= 12.0 and -6.0 <= self.nz_min_g < 1.0):
            raise ValueError(f"nz limits must satisfy 1 < nz_max_g <= 12 and -6 <= nz_min_g < 1, got "
                             f"{self.nz_max_g}, {self.nz_min_g}")
        if not 0.0 <= self.alpha_gain_g_per_rad <= 50.0:
            raise ValueError(f"alpha_gain_g_per_rad must be 0..50, got {self.alpha_gain_g_per_rad}")
        if not 0.0 <= self.alpha_lead_s <= 1.0:
            raise ValueError(f"alpha_lead_s must be 0..1 s, got {self.alpha_lead_s}")
        if not 0.0 <= self.alpha_onset_rad <= 10 * DEG:
            raise ValueError(f"alpha_onset_rad must be 0..10 deg, got {self.alpha_onset_rad / DEG:.3g} deg")
        if not 0.5 <= self.design_weight_factor <= 2.0:
            raise ValueError(f"design_weight_factor must be 0.5..2, got {self.design_weight_factor}")


@njit(cache=True)
def nz_at_alpha(alpha_rad: float, qbar_pa: float, vt_mps: float, ps_pa: float, elevator_rad: float,
                q_rps: float, prm, s_m2: float, mass_kg: float) -> float:
    """Total load factor (g) the aircraft makes at ``alpha_rad`` (sideslip 0, the LEF on its
    schedule) at dynamic pressure ``qbar_pa`` (Pa), airspeed ``vt_mps``, static pressure ``ps_pa``,
    elevator ``elevator_rad`` (clipped to the table's +-25 deg) and pitch rate ``q_rps``, from the
    TP-1538 database (``prm``: packed ``AircraftParams``; wing area m^2, mass kg). Compiled: the
    compiled loop (``f16_sim.compiled_loop``) calls the same function."""
    lef = lef_command(alpha_rad, qbar_pa / max(ps_pa, 1.0), prm)
    de_deg = min(max(elevator_rad / DEG, -25.0), 25.0)
    cz = coefficients(alpha_rad / DEG, 0.0, de_deg, 0.0, 0.0, lef / DEG, 0.0, q_rps, 0.0, max(vt_mps, 1.0),
                      prm)[2]
    return -qbar_pa * s_m2 * cz / (mass_kg * G0_MPS2)


@njit(cache=True)
def limit_command(n_c_g: float, n_a_g: float, alpha_rad: float, q_rps: float, alpha_limit_rad: float,
                  alpha_onset_rad: float, alpha_gain_g_per_rad: float, alpha_lead_s: float,
                  nz_max_g: float, nz_min_g: float) -> tuple[float, int, float]:
    """(limited command increment g, active bits, load factor at the AoA limit g) of the module
    docstring, from the model's load factor ``n_a_g`` at the AoA limit (``nz_at_alpha``), the
    measured alpha (rad) and pitch rate (rad/s) and the weight-scaled total limits (g). Compiled,
    so ``EnvelopeProtection.limit`` and the compiled loop run the same arithmetic."""
    excess = alpha_rad + alpha_lead_s * q_rps - (alpha_limit_rad - alpha_onset_rad)
    if excess > 0.0:                       # the model's error and the entry overshoot
        n_a_g -= alpha_gain_g_per_rad * excess
    hi_alpha, hi_g, lo_g = n_a_g - 1.0, nz_max_g - 1.0, nz_min_g - 1.0
    out, active = n_c_g, 0
    if out > hi_g:
        out, active = hi_g, G_MAX
    if out > hi_alpha:
        out, active = hi_alpha, AOA_LIMIT
    if out < lo_g:
        out, active = lo_g, G_MIN
    return out, active, n_a_g


class EnvelopeProtection:
    """Clips the Nz command increment (g) to the AoA and g limits of the module docstring."""

    def __init__(self, settings: ProtectionSettings, params: AircraftParams, weight_factor: float):
        """``params``: the aircraft as the FCS knows it (mass, wing area, LEF law, aero database);
        ``weight_factor`` its weight relative to the nominal one."""
        self.st = settings
        self.prm = params.packed
        self.mass_kg, self.s_m2 = params.mass_kg, params.wing_area_m2
        scale = min(1.0, settings.design_weight_factor / weight_factor)
        self.nz_max_g, self.nz_min_g = settings.nz_max_g * scale, settings.nz_min_g * scale
        self.active = 0
        self.nz_alpha_limit_g = math.nan

    def nz_at_alpha_limit(self, qbar_pa: float, vt_mps: float, ps_pa: float, elevator_rad: float,
                          q_rps: float) -> float:
        """Total load factor (g) at the AoA limit and the present flight condition."""
        return nz_at_alpha(self.st.alpha_limit_rad, qbar_pa, vt_mps, ps_pa, elevator_rad, q_rps,
                           self.prm, self.s_m2, self.mass_kg)

    def limit(self, n_c_g: float, *, vt_mps: float, ps_pa: float, mach: float, elevator_rad: float,
              q_rps: float, alpha_rad: float = math.nan) -> float:
        """The limited command increment (g); sets ``active`` (bits AOA_LIMIT, G_MAX, G_MIN)."""
        qbar = 0.5 * GAMMA_AIR * ps_pa * mach * mach
        n_a = self.nz_at_alpha_limit(qbar, vt_mps, ps_pa, elevator_rad, q_rps)
        st = self.st
        out, active, self.nz_alpha_limit_g = limit_command(
            float(n_c_g), n_a, float(alpha_rad), float(q_rps), st.alpha_limit_rad, st.alpha_onset_rad,
            st.alpha_gain_g_per_rad, st.alpha_lead_s, self.nz_max_g, self.nz_min_g)
        self.active = int(active)
        return float(out)


__all__ = ["AOA_LIMIT", "G_MAX", "G_MIN", "EnvelopeProtection", "ProtectionSettings", "limit_command",
           "nz_at_alpha"]
