"""The flight control system: input validation, envelope protection (AoA and g limits on the Nz
command), the scheduled longitudinal EMF law, the lateral SAS and the throttle (hold or
autothrottle), at a fixed frame rate.

``FlightControlSystem.step(sample, pilot)`` takes a sensor sample (``f16_plant.sensors``
``SAMPLE_NAMES`` order, or a dict of those names) and the pilot inputs, and returns the
commands [throttle, elevator, aileron, rudder] (1, rad, rad, rad) and a status. A measurement
that is NaN, Inf or outside ``valid_ranges`` is rejected: the last good value is used and its
bit is set in ``status.input_faults``; nothing invalid reaches a filter or the integral.
A scheduling variable outside the schedule's grid (edge gains held) sets its bit in
``status.schedule_out_of_range`` (``f16_fcs.schedule.VARIABLES`` order) and logs one warning per
excursion (on entry, with the value and the designed range) and one line on return.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from f16_plant.atmosphere import GAMMA_AIR
from f16_plant.params import nominal
from f16_plant.sensors import IS

from f16_fcs.autothrottle import Autothrottle, AutothrottleGains
from f16_fcs.lateral import LateralGains, LateralSas
from f16_fcs.longitudinal import LongitudinalLaw, LongitudinalSettings
from f16_fcs.protection import EnvelopeProtection, ProtectionSettings
from f16_fcs.schedule import DEFAULT_SCHEDULE, VARIABLES, GainSchedule, load_schedule

DEFAULT_FCS = Path(__file__).resolve().parent / "config" / "fcs.yaml"
INPUTS = ("vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g", "ps_pa", "mach", "p_rps", "r_rps",
          "phi_rad", "beta_rad")
_SAMPLE_INDEX = [IS[n] for n in INPUTS]       # positions in the sensor-sample contract
log = logging.getLogger("f16_fcs")
EXCURSION_HYSTERESIS = 0.01      # fraction of a scheduling variable's grid span
ENGAGE_FADE_S = 1.0              # pilot command faded in after (re-)engagement


@dataclass(frozen=True)
class FcsConfig:
    rate_hz: float
    reschedule_s: float
    lateral: LateralGains
    autothrottle: AutothrottleGains
    valid_ranges: dict[str, tuple[float, float]]
    protection: ProtectionSettings = ProtectionSettings()
    speed_term_limit_g: float = math.inf       # f16_fcs.longitudinal.LongitudinalSettings (g)
    trim_speed_band_mps: float = 0.0           # f16_fcs.longitudinal.LongitudinalSettings (m/s)

    @property
    def dt_s(self) -> float:
        return 1.0 / self.rate_hz


def load_fcs_config(path: str | Path = DEFAULT_FCS) -> FcsConfig:
    """The FCS settings from ``path`` (``f16_fcs.config_schema.FcsFile``); InputError naming the
    file, the field and the value otherwise."""
    from f16_plant.loading import load

    from f16_fcs.config_schema import FcsFile

    f = load(path, FcsFile, "FCS settings file")
    ranges = {n: (r.low, r.high) for n, r in ((n, getattr(f.valid_ranges, n)) for n in INPUTS)}
    return FcsConfig(f.rate_hz, f.reschedule_s, LateralGains(**f.lateral.model_dump()),
                     AutothrottleGains(**f.autothrottle.model_dump()), ranges,
                     ProtectionSettings(**f.protection.model_dump()),
                     f.longitudinal.speed_term_limit_g, f.longitudinal.trim_speed_band_mps)


@dataclass
class PilotInput:
    """Pilot and mode inputs: Nz command increment (g) or stick force (N, pull positive; used
    when not None), roll-rate command (rad/s), throttle (0..1, used when the autothrottle is off),
    autothrottle on/off and its speed (m/s, None: the speed at engagement)."""

    nz_cmd_g: float = 0.0
    stick_force_n: float | None = None
    roll_rate_cmd_rps: float = 0.0
    throttle: float = math.nan
    autothrottle: bool = False
    speed_ref_mps: float | None = None

    @classmethod
    def from_values(cls, d: dict[str, float]) -> PilotInput:
        """From the values of a /pilot/input message (``PILOT_NAMES``; nz_cmd_g required, the
        others optional); ValueError naming a missing or non-finite value."""
        bad = [k for k, v in d.items() if not math.isfinite(v)]
        if bad or "nz_cmd_g" not in d:
            raise ValueError(f"not finite: {bad}" if bad else "no nz_cmd_g")
        return cls(d["nz_cmd_g"], d.get("stick_force_n"), d.get("roll_rate_cmd_rps", 0.0),
                   d.get("throttle", math.nan), bool(d.get("autothrottle", 0.0)), d.get("speed_ref_mps"))


@dataclass
class FcsStatus:
    input_faults: int = 0                       # bit i: INPUTS[i] rejected this frame
    rejected_total: dict[str, int] = field(default_factory=dict)
    elevator_saturated: bool = False
    scheduling_clamped: list[str] = field(default_factory=list)
    schedule_out_of_range: int = 0              # bit i: VARIABLES[i] outside the schedule's grid
    protection_active: int = 0                  # f16_fcs.protection bits: 1 AoA, 2 +g, 4 -g limit
    nz_cmd_limited_g: float = 0.0               # the command increment after the limiters (g)

    def faulted(self) -> list[str]:
        return [n for i, n in enumerate(INPUTS) if self.input_faults >> i & 1]


class FlightControlSystem:
    def __init__(self, schedule: GainSchedule | None = None, config: FcsConfig | None = None, *,
                 xcg: float = 0.30, weight_factor: float = 1.0):
        self.cfg = config or load_fcs_config()
        self.schedule = schedule or load_schedule(DEFAULT_SCHEDULE)
        dt = self.cfg.dt_s
        self.lon = LongitudinalLaw(self.schedule, LongitudinalSettings(
            dt, self.cfg.reschedule_s, xcg, weight_factor, self.cfg.speed_term_limit_g,
            self.cfg.trim_speed_band_mps))
        params = nominal().with_weight_factor(weight_factor).with_xcg(xcg)
        self.protection = EnvelopeProtection(self.cfg.protection, params, weight_factor)
        self.lat = LateralSas(self.cfg.lateral, dt)
        self.at = Autothrottle(self.cfg.autothrottle, dt)
        self.last_good = np.full(len(INPUTS), np.nan)
        self._lo = np.array([self.cfg.valid_ranges[n][0] for n in INPUTS])
        self._hi = np.array([self.cfg.valid_ranges[n][1] for n in INPUTS])
        self.status = FcsStatus(rejected_total={n: 0 for n in INPUTS})
        self.throttle = math.nan
        self._at_on = False
        self._frames_engaged = 0

    def _validate(self, sample) -> np.ndarray:
        if isinstance(sample, dict):
            raw = np.array([float(sample.get(n, math.nan)) for n in INPUTS])
        else:
            from f16_plant.sensors import IS  # the sample contract's layout
            raw = np.asarray(sample, float)[[IS[n] for n in INPUTS]]
        with np.errstate(invalid="ignore"):
            ok = (raw >= self._lo) & (raw <= self._hi)        # False for NaN
        bad = ~ok
        self.status.input_faults = 0
        if bad.any():
            for i in np.nonzero(bad)[0]:
                self.status.input_faults |= 1 << int(i)
                self.status.rejected_total[INPUTS[i]] += 1
            self.last_good = np.where(ok, raw, self.last_good)
        else:
            self.last_good = raw
        return self.last_good.copy()

    def engage(self, sample, *, elevator_rad: float, throttle: float,
               speed_ref_mps: float | None = None) -> None:
        """Start flying from the current condition (bumpless in elevator and throttle)."""
        y = self._validate(sample)
        if not np.all(np.isfinite(y)):
            missing = [n for n, v in zip(INPUTS, y) if not np.isfinite(v)]
            raise ValueError(f"cannot engage: no valid value yet for {missing}")
        d = dict(zip(INPUTS, y))
        self.lon.engage(np.array([d["vt_mps"], d["alpha_rad"], d["q_rps"], d["theta_rad"], d["nz_g"],
                                  d["ps_pa"], d["mach"]]), elevator_rad, v_ref_mps=speed_ref_mps)
        self.lat.engage(d["phi_rad"], d["r_rps"], d["p_rps"], d["alpha_rad"])
        self.throttle = float(throttle)
        self.at.engage(self.throttle, self.lon.v_ref)
        self._frames_engaged = 0

    def step(self, sample, pilot: PilotInput) -> np.ndarray:
        """One frame: commands [throttle, elevator rad, aileron rad, rudder rad]."""
        d = dict(zip(INPUTS, self._validate(sample)))
        n_c = self.lon.stick_to_nz(pilot.stick_force_n) if pilot.stick_force_n is not None else pilot.nz_cmd_g
        if not math.isfinite(n_c):
            n_c = 0.0
        # the law engages with its command model at rest: a command already held then (a restart
        # mid-manoeuvre) is faded in over ENGAGE_FADE_S instead of being flown as a step
        self._frames_engaged += 1
        n_c *= min(1.0, self._frames_engaged * self.cfg.dt_s / ENGAGE_FADE_S)
        if pilot.autothrottle and not self._at_on:       # switching on: bumpless from the current throttle
            self.at.engage(self.throttle, pilot.speed_ref_mps or d["vt_mps"])
            self.lon.v_ref = self.at.v_ref
        self._at_on = pilot.autothrottle
        y = np.array([d["vt_mps"], d["alpha_rad"], d["q_rps"], d["theta_rad"], d["nz_g"], d["ps_pa"],
                      d["mach"]])
        n_c = self.protection.limit(n_c, vt_mps=d["vt_mps"], ps_pa=d["ps_pa"], mach=d["mach"],
                                    elevator_rad=self.lon.cmd, q_rps=d["q_rps"], alpha_rad=d["alpha_rad"])
        self.status.protection_active = self.protection.active
        self.status.nz_cmd_limited_g = n_c
        de = self.lon.step(y, n_c)
        qbar = 0.5 * GAMMA_AIR * d["ps_pa"] * d["mach"] ** 2
        da, dr = self.lat.step(d["p_rps"], d["r_rps"], d["phi_rad"], pilot.roll_rate_cmd_rps,
                               alpha_rad=d["alpha_rad"], beta_rad=d["beta_rad"],
                               theta_rad=d["theta_rad"], qbar_pa=qbar)
        if self._at_on:
            self.throttle = self.at.step(d["vt_mps"])
        elif math.isfinite(pilot.throttle):
            self.throttle = min(max(pilot.throttle, 0.0), 1.0)
        self.status.elevator_saturated = self.lon.saturated
        st = self.lon.st
        self._track_excursions((d["ps_pa"], d["mach"], st.xcg, st.weight_factor))
        return np.array([self.throttle, de, da, dr])

    def _track_excursions(self, x: tuple) -> None:
        """Out-of-range bits with hysteresis: a variable is out when it leaves the grid and back
        when it is inside by ``EXCURSION_HYSTERESIS`` of the grid's span (so measurement noise at
        an edge is one excursion, not one per frame); one warning per excursion, one info line on
        return."""
        out = set(self.status.scheduling_clamped)
        for i, (name, unit) in enumerate(VARIABLES):
            bp = self.schedule.breakpoints[name]
            lo, hi = float(bp[0]), float(bp[-1])
            band = EXCURSION_HYSTERESIS * (hi - lo)
            if name not in out and not lo <= x[i] <= hi:
                out.add(name)
                log.warning("scheduling variable %s = %.5g %s outside the designed range [%.5g, %.5g]: "
                            "edge gains held", name, x[i], unit, lo, hi)
            elif name in out and lo + band <= x[i] <= hi - band:
                out.discard(name)
                log.info("scheduling variable %s = %.5g %s back inside the designed range", name, x[i], unit)
        self.status.scheduling_clamped = [n for n, _ in VARIABLES if n in out]
        self.status.schedule_out_of_range = sum(1 << i for i, (n, _) in enumerate(VARIABLES) if n in out)

    def frame_record(self, pilot: PilotInput, cmd: np.ndarray) -> tuple:
        """What a frame logs after ``step``: (Nz command g, command-model target of the next frame g,
        throttle, elevator rad, aileron rad, rudder rad, input-fault bits, elevator saturated,
        autothrottle on, Nz command after the limiters g, protection bits, schedule out-of-range
        bits)."""
        n_c = pilot.nz_cmd_g if pilot.stick_force_n is None else self.lon.stick_to_nz(pilot.stick_force_n)
        g_out = self.lon.tgt.output(np.zeros(1))
        s = self.status
        return (n_c, float(g_out[0]), cmd[0], cmd[1], cmd[2], cmd[3], s.input_faults,
                self.lon.saturated, pilot.autothrottle, s.nz_cmd_limited_g, s.protection_active,
                s.schedule_out_of_range)


def warm_up(schedule: GainSchedule | None = None, config: FcsConfig | None = None, frames: int = 25) -> None:
    """Fly a throwaway flight control system ``frames`` frames (two re-interpolations of the
    gains at the default 0.1 s) on ``f16_plant.warm.warm_up_sample``, so that the compiled
    kernels of the law, the limiter and the schedule are loaded now, not in a flight's first
    frames (``f16_plant.warm``)."""
    from f16_plant.warm import WARM_UP_TRIM, warm_up_sample

    fcs = FlightControlSystem(schedule, config)
    s = warm_up_sample()
    fcs.engage(s, elevator_rad=WARM_UP_TRIM["elevator_rad"], throttle=WARM_UP_TRIM["throttle"])
    pilot = PilotInput(nz_cmd_g=0.1, throttle=WARM_UP_TRIM["throttle"])
    for _ in range(frames):
        fcs.step(s, pilot)
