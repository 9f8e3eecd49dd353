"""EMF synthesis model and its LQRy gains (design-reference.md sec. 0, 1.4, 2).

Synthesis-model state (SI, deviations from trim), input u = elevator command (rad):

    x_s = [V m/s, alpha rad, q rad/s, theta rad,     plant (longitudinal linearisation)
           elevator rad,                              actuator  d/dt = w_a (v - elevator)
           pade,                                      1st-order Pade of the delay: v = 2 x_d - u
           w1, w2, w3,                                shaping filter W(s) on the error e
           x_I]                                       feedback integral  d/dt x_I = W(s) e

    e = Nz + c_V V               (g; Nz at the accelerometer, c_V < 0 the speed term; the
                                  command enters as a reference, see ``controller``)

W(s) = k (s^2 + 2 zeta_z w_z s + w_z^2)(s + a_z) / ((s + w_f)(s^2 + 1.4 w_f s + w_f^2)),
w_f = ratio * w_z, W(0) = 1: the three added zeros. Criterion z = [x_I ; W e] with
Q = diag(q_lp, q_sp, q_speed) and a third criterion output, the airspeed deviation: the
short-period penalty weighs the shaped error, the long-period penalty its integral and the speed
(the phugoid). Without the speed term the criterion's spectral factor is
W(s) E(s) (sqrt(q_lp) + sqrt(q_sp) s) / s and, as the weights grow, three closed-loop poles go
to the added zeros and one to -sqrt(q_lp/q_sp) (Harvey & Stein 1978; Gupta 1980). The small
speed weight moves the slow closed-loop pair off the lightly damped zeros of (Nz + c_V V)/de
near the origin; without it that pair has zeta ~ 0.1 and every sensor break has < 2 dB of gain
margin there.
The explicit command model M(s) = w_z^2 / (s^2 + 2 zeta_z w_z s + w_z^2) and its feed-forward
live in the controller (``controller``): the feedback designed here only acts on deviations from
the model's reference, so the command response comes from the command path, not from feedback
gain (design-reference.md sec. 0 lesson 2, sec. 3.4). Bryson scaling: q_sp = s / e_max^2, q_lp = w_c^2 q_sp,
R = 1 / elevator_max^2, with s the tuned weight scale.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from f16_fcs.law_linear import realise_matrices

from f16_design.handling import TargetZeros
from f16_design.lqry import LqryResult, lqry

PLANT_STATES = ("vt_mps", "alpha_rad", "q_rps", "theta_rad")
SYNTHESIS_STATES = PLANT_STATES + ("elevator_rad", "pade", "w1", "w2", "w3", "integral")
# slices of SYNTHESIS_STATES
SL_PLANT, SL_ACT, SL_PADE, SL_W, SL_I = (slice(0, 4), slice(4, 5), slice(5, 6), slice(6, 9),
                                         slice(9, 10))


@dataclass(frozen=True)
class SynthesisSettings:
    """Fixed settings of the synthesis model (units in the names)."""

    actuator_bandwidth_rad_s: float
    delay_s: float
    filter_pole_ratio: float
    speed_term_g_per_mps: float
    error_max_g: float
    elevator_max_rad: float
    lp_crossover_rad_s: float
    speed_max_mps: float


@dataclass(frozen=True)
class PlantModel:
    """Longitudinal plant (V, alpha, q, theta) with elevator-position input; Nz (g) row."""

    a: np.ndarray       # 4x4
    b: np.ndarray       # 4x1, per rad of elevator
    c_nz: np.ndarray    # 1x4, g per state unit
    d_nz: float         # g/rad of elevator
    airspeed_mps: float

    @classmethod
    def from_long(cls, long_sys: ct.StateSpace, airspeed_mps: float) -> PlantModel:
        """From ``Linearization.longitudinal(...)`` (first input: elevator_rad; output nz_g); the
        first four states must be (V, alpha, q, theta), any further ones (the LEF) are kept."""
        if tuple(long_sys.state_labels[:4]) != PLANT_STATES:
            raise ValueError(f"longitudinal model states must start with {PLANT_STATES}, "
                             f"got {tuple(long_sys.state_labels)}")
        n = len(long_sys.state_labels) - (1 if "alt_m" in long_sys.state_labels else 0)
        a = np.asarray(long_sys.A)[:n, :n]
        b = np.asarray(long_sys.B)[:n, :1]
        io = list(long_sys.output_labels).index("nz_g")
        return cls(a, b, np.asarray(long_sys.C)[io:io + 1, :n], float(long_sys.D[io, 0]),
                   float(airspeed_mps))

    def residualised(self) -> PlantModel:
        """The (V, alpha, q, theta) model with the states after the fourth (the LEF and its
        lead-lag, poles near -6 and -8.5 rad/s) residualised: x_f = -A_ff^-1 (A_fs x_s + B_f u).
        Keeps the flap's quasi-steady effect on the short period (at 15 000 ft / 500 ft/s it
        moves omega_sp from 1.07 to 1.52 rad/s and zeta from 0.73 to 0.51)."""
        if self.a.shape[0] == 4:
            return self
        a, b, c = self.a, self.b, self.c_nz
        s, f = slice(0, 4), slice(4, None)
        inv = np.linalg.inv(a[f, f])
        return PlantModel(a[s, s] - a[s, f] @ inv @ a[f, s], b[s] - a[s, f] @ inv @ b[f],
                          c[:, s] - c[:, f] @ inv @ a[f, s], float(self.d_nz - (c[:, f] @ inv @ b[f])[0, 0]),
                          self.airspeed_mps)


def shaping_filter_tf(zeros: TargetZeros, pole_ratio: float) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of W(s), highest power first, den monic, W(0) = 1."""
    wf = pole_ratio * zeros.omega_rad_s
    num = zeros.polynomial()
    den = np.polymul([1.0, wf], [1.0, 1.4 * wf, wf ** 2])
    return num * den[-1] / num[-1], den


def realise(num, den) -> ct.StateSpace:
    """``f16_fcs.law_linear.realise_matrices`` as a python-control system."""
    return ct.ss(*realise_matrices(num, den))


def shaping_filter(zeros: TargetZeros, pole_ratio: float) -> ct.StateSpace:
    """W(s) of the module docstring, realised by ``realise``."""
    return realise(*shaping_filter_tf(zeros, pole_ratio))


def command_model(zeros: TargetZeros) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A_m, B_m, C_m) of M(s) = w^2 / (s^2 + 2 zeta w s + w^2), states (n_m g, dn_m/dt g/s)."""
    w, z = zeros.omega_rad_s, zeros.zeta
    return (np.array([[0.0, 1.0], [-w * w, -2 * z * w]]), np.array([[0.0], [w * w]]),
            np.array([[1.0, 0.0]]))


@dataclass(frozen=True)
class SynthesisModel:
    """x' = A x + B u, criterion z = Cz x + Dz u; names in ``SYNTHESIS_STATES``."""

    a: np.ndarray
    b: np.ndarray
    cz: np.ndarray
    dz: np.ndarray
    c_e: np.ndarray     # error row e = c_e x (g)
    w: ct.StateSpace
    zeros: TargetZeros

    def criterion_tf_zeros(self) -> np.ndarray:
        """Finite zeros of the shaped error W e from u (the integral state removed)."""
        n = SL_I.start
        sys = ct.ss(self.a[:n, :n], self.b[:n], self.cz[1:2, :n], self.dz[1:2])
        return np.asarray(ct.zeros(sys))


def synthesis_model(plant: PlantModel, zeros: TargetZeros, s: SynthesisSettings) -> SynthesisModel:
    """Assemble the synthesis model of the module docstring."""
    n = len(SYNTHESIS_STATES)
    a, b = np.zeros((n, n)), np.zeros((n, 1))
    p, act, pade, wsl, isl = SL_PLANT, SL_ACT.start, SL_PADE.start, SL_W, SL_I.start
    a[p, p] = plant.a
    a[p, act] = plant.b[:, 0]
    wa, tau = s.actuator_bandwidth_rad_s, s.delay_s
    a[act, act], a[act, pade], b[act, 0] = -wa, 2.0 * wa, -wa        # elevator' = wa (2 x_d - u - de)
    a[pade, pade], b[pade, 0] = -2.0 / tau, 2.0 / tau                 # x_d' = (2/tau)(u - x_d)
    c_e = np.zeros((1, n))
    c_e[0, p] = plant.c_nz[0]
    c_e[0, SL_PLANT.start] += s.speed_term_g_per_mps
    c_e[0, act] = plant.d_nz
    w = shaping_filter(zeros, s.filter_pole_ratio)
    aw, bw, cw, dw = (np.asarray(m) for m in (w.A, w.B, w.C, w.D))
    a[wsl, :] += bw @ c_e
    a[wsl, wsl] += aw
    c_we = dw @ c_e
    c_we[0, wsl] += cw[0]
    a[isl, :] = c_we[0]                                                # x_I' = W e
    cz = np.zeros((3, n))
    cz[0, isl] = 1.0
    cz[1] = c_we[0]
    cz[2, SL_PLANT.start] = 1.0                                        # airspeed deviation
    return SynthesisModel(a, b, cz, np.zeros((3, 1)), c_e, w, zeros)


@dataclass(frozen=True)
class Weights:
    """LQRy weights: Q = diag(q_lp, q_sp, q_speed) on z = [x_I, W e, V], R on the elevator
    command. Long-period penalty: q_lp (integral of W e) and q_speed (airspeed, the phugoid);
    short-period penalty: q_sp (W e)."""

    q_lp: float
    q_sp: float
    q_speed: float
    r: float

    @classmethod
    def bryson(cls, s: SynthesisSettings, scale: float) -> Weights:
        q_sp = scale / s.error_max_g ** 2
        return cls(s.lp_crossover_rad_s ** 2 * q_sp, q_sp, scale / s.speed_max_mps ** 2,
                   1.0 / s.elevator_max_rad ** 2)


def solve_gains(model: SynthesisModel, weights: Weights) -> LqryResult:
    """LQRy on the synthesis model; u = -K x_s."""
    for name in ("q_lp", "q_sp", "q_speed", "r"):
        v = getattr(weights, name)
        if not (math.isfinite(v) and v >= 0) or (name != "q_speed" and v == 0):
            raise ValueError(f"weight {name} must be finite and positive, got {v!r}")
    q = np.diag([weights.q_lp, weights.q_sp, weights.q_speed])
    return lqry(model.a, model.b, model.cz, model.dz, q, np.array([[weights.r]]))
