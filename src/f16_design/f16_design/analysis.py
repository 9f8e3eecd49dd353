"""Analysis model: plant + actuator + sensors + 80 ms delay + EMF controller; margins, modes,
step response (design-reference.md sec. 3).

Loop u -> delay -> actuator -> plant -> sensors -> controller -> u, negative-feedback
convention L = -K G (closed loop 1 / (1 + L)):
- frequency-domain margins use the exact delay, G(jw) e^{-jw tau};
- eigenvalues, disk margins and time responses use a Pade approximant of order ``pade_order``.
Breaks: at the actuator input L_u = -sum_j K_j G_j, and at sensor i with the other loops
closed, L_i = -K_i G_i / (1 + L_u + K_i G_i).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import control as ct
import numpy as np
import scipy.linalg
from f16_plant.units import KNOT

from f16_design.controller import MEASUREMENTS, Controller
from f16_design.handling import cap
from f16_design.synthesis import PlantModel

LOW_BAND_RAD_S = 2 * math.pi * 0.06     # MIL-F-9490D Table III: modes below 0.06 Hz


@dataclass(frozen=True)
class SensorSpec:
    """Sensor dynamics: 'none', 'first_order' (w/(s+w)) or 'second_order' (w^2/(s^2+2 z w s+w^2))."""

    kind: str
    bandwidth_rad_s: float = math.inf
    zeta: float = 0.7

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        w, z = self.bandwidth_rad_s, self.zeta
        if self.kind == "none":
            return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
        if self.kind == "first_order":
            return np.array([[-w]]), np.array([[w]]), np.array([[1.0]]), np.zeros((1, 1))
        if self.kind == "second_order":
            return (np.array([[0.0, 1.0], [-w * w, -2 * z * w]]), np.array([[0.0], [w * w]]),
                    np.array([[1.0, 0.0]]), np.zeros((1, 1)))
        raise ValueError(f"sensor kind must be none, first_order or second_order, got {self.kind!r}")


@dataclass(frozen=True)
class AnalysisSettings:
    actuator_bandwidth_rad_s: float
    delay_s: float
    pade_order: int
    sensors: dict[str, SensorSpec]
    omega_rad_s: np.ndarray = field(default_factory=lambda: np.logspace(-3, 2.5, 1200))
    step_duration_s: float = 10.0
    step_dt_s: float = 0.01
    stick_force_per_g_n: float = 22.24


@dataclass(frozen=True)
class LoopMargins:
    """Classical margins of one broken loop (exact delay). Gain margins in dB, positive: how much
    the loop gain may rise (increase) or fall (reduction) before a crossing; inf if none."""

    gain_increase_db: float
    gain_increase_freq_rad_s: float
    gain_reduction_db: float
    gain_reduction_freq_rad_s: float
    phase_margin_deg: float
    crossover_rad_s: float
    delay_margin_s: float = math.inf   # min over gain crossings of PM_i / w_i: extra delay to instability
    # every crossing: (kind, margin, frequency rad/s), kind 'gain_increase' (dB), 'gain_reduction'
    # (dB) or 'phase' (deg); for limits that depend on the band (MIL-F-9490D Table III)
    crossings: tuple[tuple[str, float, float], ...] = ()

    @property
    def crossover_band(self) -> str:
        return "below 0.06 Hz" if self.crossover_rad_s < LOW_BAND_RAD_S else "0.06 Hz and above"


@dataclass(frozen=True)
class StepMetrics:
    """Nz response to a 1-g command step (linear analysis model, Pade delay)."""

    rise_time_s: float          # 10 -> 90 % of the command
    overshoot_pct: float        # (max Nz - command) / command
    settling_time_s: float      # last exit from +-5 % of the command within the window
    error_at_5s_g: float        # Nz(5 s) - command
    peak_elevator_rate_rad_s: float
    t_s: np.ndarray
    nz_g: np.ndarray
    q_rps: np.ndarray
    alpha_rad: np.ndarray
    elevator_rad: np.ndarray


@dataclass(frozen=True)
class ModeInfo:
    eigenvalues: tuple[complex, ...]
    wn_rad_s: float
    zeta: float


@dataclass(frozen=True)
class PointAnalysis:
    margins: dict[str, LoopMargins]     # "actuator" and each measurement name
    disk_gain_margin_db: float
    disk_phase_margin_deg: float
    closed_loop_eigenvalues: np.ndarray
    stable: bool
    short_period: ModeInfo
    cap: float
    slow_modes: tuple[ModeInfo, ...]
    step: StepMetrics | None
    stick_force_per_g_n: float
    stick_force_per_knot_n: float
    # the eigenvalues split: the feedback loop (plant, sensors, delay and the feedback part of the
    # law: what a gust or a model error sees) and the command path (the command generator's poles,
    # uncontrollable from the loop; they shape the command response only)
    feedback_eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    command_path_eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))


def _frozen(*mats) -> tuple[np.ndarray, ...]:
    out = tuple(np.array(m, dtype=float) for m in mats)
    for m in out:
        m.flags.writeable = False       # shared by every caller of the caches below
    return out


def _sensor_block(specs: dict[str, SensorSpec]):
    return _sensor_block_of(tuple(specs[name] for name in MEASUREMENTS))


@functools.lru_cache(maxsize=16)
def _sensor_block_of(specs: tuple[SensorSpec, ...]):
    """The five sensor blocks side by side: the same for every candidate and point of a design
    (cached: rebuilding it was a sixth of the candidate search)."""
    blocks = [s.matrices() for s in specs]
    return _frozen(*(scipy.linalg.block_diag(*[b[i] for b in blocks]) for i in range(4)))


def plant_side(plant: PlantModel, st: AnalysisSettings) -> tuple[np.ndarray, ...]:
    """(A, B, C, C_true) from the delayed elevator command to the 5 sensor outputs (no delay);
    C_true gives the true [V, alpha, q, theta, Nz, elevator]. States: plant (its first four are
    V, alpha, q, theta; the LEF states follow when the plant has them), elevator, sensor states."""
    wa = st.actuator_bandwidth_rad_s
    n_p = plant.a.shape[0]
    n5 = n_p + 1
    a5 = np.zeros((n5, n5))
    a5[:n_p, :n_p], a5[:n_p, n_p], a5[n_p, n_p] = plant.a, plant.b[:, 0], -wa
    b5 = np.zeros((n5, 1))
    b5[n_p, 0] = wa
    c_true = np.zeros((6, n5))
    c_true[:4, :4] = np.eye(4)
    c_true[4, :n_p], c_true[4, n_p] = plant.c_nz[0], plant.d_nz
    c_true[5, n_p] = 1.0
    sa, sb, sc, sd = _sensor_block(st.sensors)
    ns = sa.shape[0]
    y5 = c_true[:5]
    a = np.block([[a5, np.zeros((n5, ns))], [sb @ y5, sa]])
    b = np.vstack([b5, np.zeros((ns, 1))])
    c = np.hstack([sd @ y5, sc])
    return a, b, c, np.hstack([c_true, np.zeros((6, ns))])


def frequency_response(a, b, c, d, w: np.ndarray) -> np.ndarray:
    """Frequency response (len(w), p, m) of (A, B, C, D): modal form C V (jw - L)^-1 V^-1 B + D
    when the eigenvectors are well conditioned (cond < 1e8), a batched solve otherwise."""
    n = a.shape[0]
    if n == 0:
        return np.broadcast_to(d, (len(w),) + d.shape).astype(complex)
    lam, v = np.linalg.eig(a)
    if np.linalg.cond(v) < 1e8:
        cv, vb = c @ v, np.linalg.solve(v, b)
        return np.einsum("pk,wk,km->wpm", cv, 1.0 / (1j * w[:, None] - lam[None]), vb) + d[None]
    s = 1j * w[:, None, None] * np.eye(n)[None] - a[None]
    return c[None] @ np.linalg.solve(s, np.broadcast_to(b, (len(w),) + b.shape)) + d[None]


def loop_margins(l_jw: np.ndarray, w: np.ndarray) -> LoopMargins:
    """All-crossing classical margins of a SISO loop sampled on a dense log grid ``w``.

    Gain crossings (|L| = 1) and phase crossings (arg L = -180 deg + k 360 deg) are located by
    linear interpolation in log w of log|L| and of the unwrapped phase. The phase margin of a
    gain crossing is the smallest phase change, lag or lead, that puts L on -1; closed-loop
    stability itself is checked on the eigenvalues. ``control.stability_margins`` does the same
    on an FRD but spline-evaluates it about 60x slower; the unit tests check one against the
    other and against a hand-computed loop.
    """
    lw = np.log(w)
    lm = np.log(np.abs(l_jw))
    ph = np.degrees(np.unwrap(np.angle(l_jw)))
    up, down, pms = [], [], []
    i = np.nonzero(np.sign(lm[:-1]) * np.sign(lm[1:]) < 0)[0]
    for j in i:
        f = lm[j] / (lm[j] - lm[j + 1])
        p = ph[j] + f * (ph[j + 1] - ph[j])
        pms.append((abs((p + 180.0 + 180.0) % 360.0 - 180.0), math.exp(lw[j] + f * (lw[j + 1] - lw[j]))))
    k = np.floor((ph + 180.0) / 360.0)
    for j in np.nonzero(k[:-1] != k[1:])[0]:
        target = 360.0 * max(k[j], k[j + 1]) - 180.0
        f = (target - ph[j]) / (ph[j + 1] - ph[j])
        mag_db = 20.0 / math.log(10.0) * (lm[j] + f * (lm[j + 1] - lm[j]))
        freq = math.exp(lw[j] + f * (lw[j + 1] - lw[j]))
        (up if mag_db < 0 else down).append((abs(mag_db), freq))
    gi = min(up, default=(math.inf, math.nan))
    gr = min(down, default=(math.inf, math.nan))
    pmin = min(pms, default=(math.inf, math.nan))
    dm = min((math.radians(p) / f for p, f in pms if f > 0), default=math.inf)
    crossings = tuple([("gain_increase", v, f) for v, f in up] + [("gain_reduction", v, f) for v, f in down]
                      + [("phase", v, f) for v, f in pms])
    return LoopMargins(gi[0], gi[1], gr[0], gr[1], pmin[0], pmin[1], dm, crossings)


@functools.lru_cache(maxsize=16)
def _pade_ss(tau: float, order: int):
    num, den = ct.pade(tau, order)
    sys = ct.tf2ss(num, den)
    return _frozen(sys.A, sys.B, sys.C, sys.D)


def closed_loop(plant: PlantModel, k: Controller, st: AnalysisSettings):
    """Closed-loop (A, B_r, C_true, index of plant-side states) with the Pade delay."""
    ag, bg, cg, ct_true = plant_side(plant, st)
    ap, bp, cp, dp = _pade_ss(st.delay_s, st.pade_order)
    npd, ng = ap.shape[0], ag.shape[0]
    # plant side with delay: [pade, G]
    a1 = np.block([[ap, np.zeros((npd, ng))], [bg @ cp, ag]])
    b1 = np.vstack([bp, bg @ dp])
    c1 = np.hstack([np.zeros((cg.shape[0], npd)), cg])
    ctr = np.hstack([np.zeros((ct_true.shape[0], npd)), ct_true])
    nk = k.a.shape[0]
    a = np.block([[a1 + b1 @ k.d_y @ c1, b1 @ k.c], [k.b_y @ c1, k.a]])
    b_r = np.vstack([b1 @ k.d_r, k.b_r])
    c_true = np.hstack([ctr, np.zeros((ctr.shape[0], nk))])
    c_u = np.hstack([k.d_y @ c1, k.c])
    return a, b_r, np.vstack([c_true, c_u]), b1, k.d_r


def _mode_from_pair(lams) -> ModeInfo:
    lams = tuple(complex(x) for x in lams)
    if len(lams) == 2 and abs(lams[0].imag) > 1e-9:
        wn = abs(lams[0])
        return ModeInfo(lams, wn, -lams[0].real / wn)
    if len(lams) == 2:
        r1, r2 = lams[0].real, lams[1].real
        if r1 * r2 > 0:
            wn = math.sqrt(r1 * r2)
            return ModeInfo(lams, wn, -(r1 + r2) / (2 * wn))
        return ModeInfo(lams, math.nan, math.nan)
    lam = lams[0]
    return ModeInfo(lams, abs(lam.real), 1.0 if lam.real < 0 else -1.0)


def identify_modes(a: np.ndarray, b_dist: np.ndarray, c_alpha: np.ndarray,
                   slow_limit_rad_s: float = 0.3) -> tuple[ModeInfo, tuple[ModeInfo, ...], np.ndarray]:
    """Short-period-like pair: of the complex pairs between 1 and 12 rad/s (Level 1 needs
    omega_sp >= 1 rad/s; 0.5..12 if there is none), the one that contributes most to the
    angle-of-attack step response to an elevator disturbance, |residue / lambda| (two real roots,
    equivalent zeta > 1, if there is no complex pair); slow modes: every eigenvalue below
    ``slow_limit_rad_s``."""
    lam, vl, vr = scipy.linalg.eig(a, left=True, right=True)
    res = np.abs((c_alpha @ vr).ravel() * (vl.conj().T @ b_dist).ravel()
                 / np.einsum("ij,ij->j", vl.conj(), vr)) / np.maximum(np.abs(lam), 1e-12)
    band = (np.abs(lam) >= 1.0) & (np.abs(lam) < 12.0)
    if not np.any(band & (lam.imag > 1e-9)):
        band = (np.abs(lam) > 0.5) & (np.abs(lam) < 12.0)
    cplx = [i for i in range(len(lam)) if band[i] and lam[i].imag > 1e-9]
    reals = sorted([i for i in range(len(lam)) if band[i] and abs(lam[i].imag) <= 1e-9],
                   key=lambda j: -res[j])[:2]
    sp = ModeInfo((), math.nan, math.nan)
    best_c = max(cplx, key=lambda j: res[j], default=None)
    if best_c is not None and (len(reals) < 2 or 2 * res[best_c] >= res[reals[0]] + res[reals[1]]):
        sp = _mode_from_pair((lam[best_c], lam[best_c].conjugate()))
    elif len(reals) == 2:
        sp = _mode_from_pair(lam[reals])
    slow = []
    for i in np.argsort(np.abs(lam)):
        if abs(lam[i]) >= slow_limit_rad_s or lam[i].imag < -1e-9:
            continue
        pair = (lam[i], lam[i].conjugate()) if lam[i].imag > 1e-9 else (lam[i],)
        slow.append(_mode_from_pair(pair))
    return sp, tuple(slow), lam


def step_metrics(a, b_r, c_out, st: AnalysisSettings) -> StepMetrics:
    """Exact ZOH simulation of a 1-g command step; c_out rows: V, alpha, q, theta, Nz, de, u."""
    n = a.shape[0]
    m = scipy.linalg.expm(np.block([[a, b_r], [np.zeros((1, n + 1))]]) * st.step_dt_s)
    phi, gam = m[:n, :n], m[:n, n:]
    steps = int(round(st.step_duration_s / st.step_dt_s))
    x = np.zeros((n, 1))
    ys = np.empty((steps + 1, c_out.shape[0]))
    ys[0] = 0.0
    for i in range(steps):
        x = phi @ x + gam
        ys[i + 1] = (c_out @ x)[:, 0]
    t = np.arange(steps + 1) * st.step_dt_s
    nz = ys[:, 4]
    cmd = 1.0
    t10 = t[np.argmax(nz >= 0.1 * cmd)] if np.any(nz >= 0.1 * cmd) else math.nan
    t90 = t[np.argmax(nz >= 0.9 * cmd)] if np.any(nz >= 0.9 * cmd) else math.nan
    outside = np.nonzero(np.abs(nz - cmd) > 0.05 * cmd)[0]
    settle = t[outside[-1] + 1] if len(outside) and outside[-1] + 1 < len(t) else (
        0.0 if not len(outside) else math.inf)
    i5 = int(round(5.0 / st.step_dt_s))
    de_rate = np.abs(np.diff(ys[:, 5])) / st.step_dt_s
    return StepMetrics(t90 - t10, 100.0 * (nz.max() - cmd) / cmd, settle, nz[i5] - cmd,
                       float(de_rate.max()), t, nz, ys[:, 2], ys[:, 1], ys[:, 5])


def analyse(plant: PlantModel, k: Controller, st: AnalysisSettings, *, n_alpha: float,
            speed_term_g_per_mps: float, full: bool = True) -> PointAnalysis:
    """Every check of the analysis model at one design point; ``full=False`` skips the disk
    margin and the step response (NaN there), for the tuning search."""
    w = st.omega_rad_s
    ag, bg, cg, _ = plant_side(plant, st)
    g = frequency_response(ag, bg, cg, np.zeros((cg.shape[0], 1)), w)[:, :, 0]
    g = g * np.exp(-1j * w * st.delay_s)[:, None]
    fb = k.feedback_part()
    kc = frequency_response(fb.a, fb.b_y, fb.c, fb.d_y, w)[:, 0, :]
    kg = kc * g                                   # (nw, 5): K_j G_j
    l_u = -kg.sum(axis=1)
    margins = {"actuator": loop_margins(l_u, w)}
    for j, name in enumerate(MEASUREMENTS):
        if np.allclose(kg[:, j], 0.0):
            continue
        margins[name] = loop_margins(-kg[:, j] / (1.0 + l_u + kg[:, j]), w)
    a, b_r, c_out, b_dist, _ = closed_loop(plant, k, st)
    b_dist_full = np.vstack([b_dist, np.zeros((a.shape[0] - b_dist.shape[0], 1))])
    sp, slow, lam = identify_modes(a, b_dist_full, c_out[1:2])
    stable = bool(np.max(lam.real) < 0.0)
    a_fb = closed_loop(plant, fb, st)[0]
    lam_fb = np.linalg.eigvals(a_fb)
    gen = [i for i, n in enumerate(k.state_names) if n.startswith("generator")]
    lam_gen = np.linalg.eigvals(k.a[np.ix_(gen, gen)]) if gen else np.zeros(0, complex)
    per_knot = st.stick_force_per_g_n * speed_term_g_per_mps * KNOT
    cap_cl = cap(sp.wn_rad_s, n_alpha) if math.isfinite(sp.wn_rad_s) else math.nan
    if not full:
        return PointAnalysis(margins, math.nan, math.nan, lam, stable, sp, cap_cl, slow, None,
                             math.nan, per_knot, lam_fb, lam_gen)
    # disk margin at the actuator input with the Pade delay (python-control, SISO)
    ap, bp, cp, dp = _pade_ss(st.delay_s, st.pade_order)
    npd, ng = ap.shape[0], ag.shape[0]
    g_pade = ct.ss(np.block([[ap, np.zeros((npd, ng))], [bg @ cp, ag]]), np.vstack([bp, bg @ dp]),
                   np.hstack([np.zeros((cg.shape[0], npd)), cg]), np.zeros((cg.shape[0], 1)))
    loop = -(ct.ss(fb.a, fb.b_y, fb.c, fb.d_y) * g_pade)
    _, dgm, dpm = ct.disk_margins(loop, w[w > 1e-2][::4])
    step = step_metrics(a, b_r, c_out, st)
    return PointAnalysis(margins, float(dgm), float(dpm), lam, stable, sp, cap_cl, slow, step,
                         st.stick_force_per_g_n / (1.0 + step.error_at_5s_g), per_knot, lam_fb, lam_gen)
