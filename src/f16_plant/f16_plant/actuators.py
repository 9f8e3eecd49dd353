"""Surface actuators and the leading-edge-flap (LEF) law.

Actuators (Russell 2003, ``F16_Actuator_Library.mdl``, manual sec. 2.5): limit the command,
then x_dot = ratelimit(K (u_cmd - x)); limits and K come from ``AircraftParams`` (rad, rad/s,
1/s). A command beyond the position limit is clamped (the physical stop), documented here.

LEF (manual sec. 2.4, after NASA TP-1538 p. 34): dLEF_cmd = 1.38 alpha_f - 9.05 qbar/ps + 1.45 deg,
alpha_f = (2s + 7.25)/(s + 7.25) alpha, realised as one integrator: alpha_f = 2 alpha + x,
x_dot = 7.25 (alpha - alpha_f); x = -alpha in steady state, where alpha_f = alpha (trim uses the
steady law). The command then drives a 0..25 deg, 25 deg/s, tau = 0.136 s actuator.
"""

from numba import njit

from f16_plant.params import (
    P_LEF_ALPHA_GAIN,
    P_LEF_BIAS_RAD,
    P_LEF_BREAK,
    P_LEF_MAX,
    P_LEF_MIN,
    P_LEF_QBAR_PS_GAIN_RAD,
)


@njit(cache=True)
def first_order(x, cmd, lo, hi, rate, k):
    """Rate of a first-order actuator: ratelimit(k (clip(cmd, lo, hi) - x), +-rate)."""
    c = min(max(cmd, lo), hi)
    xdot = k * (c - x)
    return min(max(xdot, -rate), rate)


@njit(cache=True)
def lef_filter(alpha_rad, x_rad, prm):
    """Lead-lag on alpha: returns (alpha_f_rad, x_dot_rad_s) for filter state ``x_rad``."""
    alpha_f = 2.0 * alpha_rad + x_rad
    return alpha_f, prm[P_LEF_BREAK] * (alpha_rad - alpha_f)


@njit(cache=True)
def lef_command(alpha_f_rad, qbar_over_ps, prm):
    """LEF command (rad), limited to the LEF travel."""
    cmd = (prm[P_LEF_ALPHA_GAIN] * alpha_f_rad + prm[P_LEF_QBAR_PS_GAIN_RAD] * qbar_over_ps
           + prm[P_LEF_BIAS_RAD])
    return min(max(cmd, prm[P_LEF_MIN]), prm[P_LEF_MAX])
