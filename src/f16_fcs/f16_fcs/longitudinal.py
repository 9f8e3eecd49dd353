"""The scheduled EMF longitudinal law in discrete time (``f16_fcs.law_linear`` gives the
continuous equations and their meaning; this module flies them).

Each frame of ``dt_s`` (default 10 ms, 100 Hz):
1. the measurements [V, alpha, q, theta, Nz] pass the input filters (the analysis model's sensor
   blocks, from the schedule's model settings), then become deviations:
   V - V_ref (V_ref: the reference speed, set at engagement or by the autothrottle), alpha minus
   the scheduled 1-g trim alpha (taken as in step 2), q, theta minus its value at engagement
   (a steady climb angle is absorbed by the integral; no washout: the synthesis model has none,
   and a 4 s washout left the speed mode unstable at 1-g trim alpha above 9 deg, issue 11),
   Nz minus the scheduled trim reading nz_trim (the accelerometer in the 1-g level trim,
   (g(h)/g0) cos(alpha_trim): 0.987 at 8 200 m and 8.2 deg; against 1.0 the integral wound the
   difference in, and hands off the aircraft left its trim: 154 -> 141 m/s and +74 m in 120 s
   at 8 177 m, M 0.50, issue 11, measured 2026-12-18; -0.6 m/s and +4 m with nz_trim), so a
   command n_c is an increment over level flight;
2. every ``reschedule_s`` the law's numbers are interpolated at the measured static pressure and
   Mach (and the configured xcg and weight) and the discrete blocks are rebuilt, states kept;
   the three trim values (alpha, elevator, nz) are interpolated at the same static pressure and the
   Mach of the speed V_t = V - b tanh((V - V_ref) / b) (``discrete.trim_mach``; b =
   ``trim_speed_band_mps``, fcs.yaml), i.e. at the reference speed to first order. Taken at
   the measured Mach they would move with the airspeed, a speed feedback of
   K_alpha d(alpha_trim)/dV + d(elevator_trim)/dV that the design and the clearance do not
   have: +1.6e-3 rad per m/s at 15 000 ft / 500 ft/s, three times the designed k_V and of the
   opposite sign. It left the flown phugoid neutral or unstable (issue 11, measured
   2026-12-17: the linearised slow pair at +0.0007 1/s there; after a 0.2 g, 3 s pulse the speed
   still swung 15 m/s peak to peak 500-600 s later, against 0.8 m/s now). Beyond about b the
   trims follow the airspeed, b behind, so a large quasi-static speed change (a throttle ramp,
   a zoom climb) is flown off the trims of the speed the aircraft is at;
3. the command generator (pilot Nz command n_c in g) gives u_ff and the reference states, and
   the target filter P(s) M(s) (``law_linear.target_filter_tf``, realised on its own and kept at
   the equilibrium of the command it flies when rescheduled: its coefficients depend on the
   command model only, so the target neither jumps nor drifts between cells) gives the
   target n_t; e = dNz + sat(c_V dV) - n_t goes through W(s), the speed term bounded by
   ``speed_term_limit_g`` (fcs.yaml): linear, as designed and cleared, for small speed changes;
   after a large one (a 5 g pull bleeds 70-90 m/s) it costs at most that much Nz;
4. u = u_ff - K_p (dy - x_r) - K_a d_a - K_d d_d - K_w x_w - u_I, elevator command
   = scheduled trim elevator + u, then position- and rate-limited like the actuator;
5. the integral in velocity form, u_I += dt K_I(rho) w, so a gain change does not move the
   elevator; anti-windup: while the limited command differs from the demand, u_I is not moved in
   the direction that would deepen the saturation (conditional integration); the actuator and
   delay models d_a, d_d are driven by the *applied* feedback part, so they track the real
   surface during saturation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from f16_fcs.discrete import DiscreteLti, input_filters, rate_limit, trim_mach
from f16_fcs.law_linear import LawPoint, realise_matrices, target_filter_tf
from f16_fcs.schedule import MEASUREMENTS, GainSchedule

GAIN_SCALE_RANGE = (0.01, 100.0)   # the loop-gain test hook: -40..+40 dB covers every margin test


@dataclass(frozen=True)
class LongitudinalSettings:
    dt_s: float = 0.01
    reschedule_s: float = 0.1
    xcg: float = 0.30
    weight_factor: float = 1.0
    speed_term_limit_g: float = math.inf       # |c_V dV| in the tracked error at most this (g)
    trim_speed_band_mps: float = 0.0           # the trims follow V beyond V_ref +- this (m/s)


class LongitudinalLaw:
    """State and step of the longitudinal law. ``gain_scale`` multiplies the feedback part of the
    elevator command, i.e. the loop gain at the actuator input (a test hook for confirming the
    gain margins on the nonlinear aircraft; set it before ``engage``)."""

    def __init__(self, schedule: GainSchedule, settings: LongitudinalSettings = LongitudinalSettings()):
        self.gs, self.st = schedule, settings
        c = schedule.constants
        self.c_v = c["speed_term_g_per_mps"]
        self.tau, self.wa = c["delay_s"], c["actuator_bandwidth_rad_s"]
        self.de_min, self.de_max = c["elevator_min_rad"], c["elevator_max_rad"]
        self.de_rate = c["elevator_rate_rad_s"]
        self.force_per_g = c["stick_force_per_g_n"]
        self.gain_scale = 1.0
        sensors = schedule.metadata.get("model_settings", {}).get("sensors")
        if not isinstance(sensors, dict) or set(sensors) != set(MEASUREMENTS):
            raise ValueError(f"schedule metadata 'model_settings.sensors' must give the input filter of "
                             f"each of {list(MEASUREMENTS)}")
        self.filters = input_filters([(sensors[n]["kind"], float(sensors[n]["bandwidth_rad_s"]),
                                       float(sensors[n]["zeta"])) for n in MEASUREMENTS], settings.dt_s)
        self.gen = self.w = self.dev = self.tgt = None
        self.u_i = 0.0
        self.theta_ref = math.nan        # theta at engagement (rad); the integral absorbs a climb
        self.v_ref = math.nan
        self.cmd = math.nan
        self.n_c_last = 0.0              # the command the generator was last driven with (g)
        self._t_sched = -math.inf
        self.t = 0.0
        self.saturated = False
        self.law: LawPoint | None = None
        self.fields: dict | None = None

    # -- scheduling ------------------------------------------------------------------------
    def _reschedule(self, ps_pa: float, mach: float, v_mps: float) -> None:
        f = self.gs.at(ps_pa, mach, self.st.xcg, self.st.weight_factor)
        m_t = trim_mach(mach, v_mps, self.v_ref, self.st.trim_speed_band_mps)
        ft = self.gs.at(ps_pa, m_t, self.st.xcg, self.st.weight_factor)
        for name in ("alpha_trim_rad", "elevator_trim_rad", "nz_trim_g"):
            f[name] = ft[name]
        law = LawPoint.from_schedule(f, self.gs.constants)
        ag, bg, cg, dg = realise_matrices(law.generator_num, law.generator_den)
        aw, bw, cw, dw = realise_matrices(law.shaping_num, law.shaping_den)
        at, bt, ct, dtt = realise_matrices(*target_filter_tf(law))
        a_dev = np.array([[-self.wa, 2 * self.wa], [0.0, -2.0 / self.tau]])
        b_dev = np.array([[-self.wa], [2.0 / self.tau]])
        if self.gen is None:
            dt = self.st.dt_s
            self.gen, self.w = DiscreteLti(ag, bg, cg, dg, dt), DiscreteLti(aw, bw, cw, dw, dt)
            self.dev = DiscreteLti(a_dev, b_dev, np.eye(2), np.zeros((2, 1)), dt)
            self.tgt = DiscreteLti(at, bt, ct, dtt, dt)
        else:
            self.gen.reschedule(ag, bg, cg, dg)
            self.w.reschedule(aw, bw, cw, dw)
            # fast, plant-independent poles: kept at the equilibrium of the command it flies
            self.tgt.reschedule(at, bt, ct, dtt, hold_u=np.array([self.n_c_last]))
        self.law, self.fields = law, f

    def engage(self, y: np.ndarray, elevator_rad: float, *, v_ref_mps: float | None = None) -> None:
        """Initialise at the measured condition y = [V, alpha, q, theta, Nz, ps, Mach]: filters
        at steady state, references captured, the integral set so that the first command equals
        ``elevator_rad`` (bumpless engagement)."""
        v, alpha, q, theta, nz, ps, mach = (float(x) for x in y)
        self.n_c_last = 0.0
        self.v_ref = v if v_ref_mps is None else float(v_ref_mps)
        self._reschedule(ps, mach, v)
        self._t_sched = self.t
        self.filters.set_steady(np.array([v, alpha, q, theta, nz]))
        self.theta_ref = theta
        self.cmd = float(elevator_rad)
        self.u_i = 0.0
        _, u_ff, _, fb0 = self._demand(np.array([v, alpha, q, theta, nz]), 0.0, advance=False)
        want = float(elevator_rad) - self.fields["elevator_trim_rad"] - u_ff
        self.u_i = fb0 - want / self.gain_scale

    # -- one frame ---------------------------------------------------------------------------
    def _demand(self, yf: np.ndarray, n_c: float, *, advance: bool):
        f, law = self.fields, self.law
        dy = np.array([yf[0] - self.v_ref, yf[1] - f["alpha_trim_rad"], yf[2], yf[3] - self.theta_ref,
                       yf[4] - f["nz_trim_g"]])
        nc = np.array([n_c])
        g = self.gen.output(nc)
        u_ff, x_r, n_t = g[0], g[1:5], float(self.tgt.output(nc)[0])
        e = tracked_error_g(dy[4], dy[0], self.c_v, self.st.speed_term_limit_g, n_t)
        ev = np.array([e])
        w = float(self.w.output(ev)[0])
        u_fb = feedback_rad(dy, x_r, self.dev.x, self.w.x, self.u_i, law.k_plant, law.k_elevator_dev,
                            law.k_delay_dev, law.k_shaping)
        if advance:
            self.gen.advance(nc)
            self.tgt.advance(nc)
            self.w.advance(ev)
        return float(u_ff + self.gain_scale * u_fb), float(u_ff), w, float(u_fb)

    def step(self, y: np.ndarray, n_c: float) -> float:
        """One frame: y = [V, alpha, q, theta, Nz, ps, Mach] (validated), n_c the Nz command
        increment (g). Returns the elevator command (rad), limited."""
        if self.gen is None:
            raise RuntimeError("engage() the law before stepping it")
        dt = self.st.dt_s
        if self.t - self._t_sched >= self.st.reschedule_s - 1e-9:
            self._reschedule(float(y[5]), float(y[6]), float(y[0]))
            self._t_sched = self.t
        y5 = np.asarray(y[:5], dtype=float)
        yf = self.filters.output(y5)
        self.filters.advance(y5)
        u, u_ff, w, _ = self._demand(yf, n_c, advance=True)
        self.n_c_last = float(n_c)
        limited, self.saturated, self.u_i, applied_fb = limit_and_integrate(
            self.cmd, self.fields["elevator_trim_rad"], u, u_ff, w, self.u_i, self.law.k_integral,
            self.gain_scale, self.de_min, self.de_max, self.de_rate, dt)
        self.dev.advance(np.array([applied_fb]))
        self.cmd = limited
        self.t += dt
        return limited

    def stick_to_nz(self, force_n: float) -> float:
        """Pilot stick force (N, pull positive) to the Nz command increment (g)."""
        return force_n / self.force_per_g


# -- one frame's arithmetic: the one implementation, for ``LongitudinalLaw`` and the compiled loop
# (``f16_sim.compiled_loop``), so the two cannot drift apart ----------------------------------------
@njit(cache=True)
def tracked_error_g(dnz_g: float, dv_mps: float, c_v_g_per_mps: float, speed_term_limit_g: float,
                    n_t_g: float) -> float:
    """e = dNz + sat(c_V dV) - n_t (g), step 3 of the module docstring."""
    return dnz_g + min(max(c_v_g_per_mps * dv_mps, -speed_term_limit_g), speed_term_limit_g) - n_t_g


@njit(cache=True)
def feedback_rad(dy: np.ndarray, x_r: np.ndarray, dev_x: np.ndarray, w_x: np.ndarray, u_i_rad: float,
                 k_plant: np.ndarray, k_elevator_dev: float, k_delay_dev: float,
                 k_shaping: np.ndarray) -> float:
    """The feedback part of step 4 (rad): -K_p (dy - x_r) - K_a d_a - K_d d_d - K_w x_w - u_I, with
    dy the deviations [dV, dalpha, q, dtheta, ...] and x_r the generator's reference states."""
    return (np.dot(-k_plant, dy[:4] - x_r) - k_elevator_dev * dev_x[0] - k_delay_dev * dev_x[1]
            - np.dot(k_shaping, w_x) - u_i_rad)


@njit(cache=True)
def limit_and_integrate(previous_rad: float, trim_rad: float, u_rad: float, u_ff_rad: float, w: float,
                        u_i_rad: float, k_integral: float, gain_scale: float, de_min_rad: float,
                        de_max_rad: float, de_rate_rad_s: float,
                        dt_s: float) -> tuple[float, bool, float, float]:
    """Steps 4-5 of the module docstring: (elevator command rad, position- and rate-limited; whether
    the limit is active; the next integral u_I rad; the applied feedback part rad that drives the
    actuator and delay models d_a, d_d)."""
    demand = trim_rad + u_rad
    limited = rate_limit(previous_rad, demand, de_min_rad, de_max_rad, de_rate_rad_s, dt_s)
    saturated = abs(limited - demand) > 1e-12
    du_i = dt_s * k_integral * w
    if not (saturated and (-du_i) * (demand - limited) > 0):
        u_i_rad += du_i
    return limited, saturated, u_i_rad, ((limited - trim_rad) - u_ff_rad) / gain_scale
