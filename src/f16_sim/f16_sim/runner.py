"""The offline closed-loop runner: plant (RK4) + sensors + flight control system in lockstep.

Order in each plant step of ``plant_dt_s`` (default 5 ms), the same order the ROS graph keeps:
on a controller frame (every ``FcsConfig.dt_s``, 10 ms by default) the FCS reads the sensor
sample delivered now and computes its commands, which reach the actuators one frame plus
``TRANSPORT_S`` (45 ms) later; then the plant advances one step with the commands that have arrived and
the sensors sample the new outputs. With the sensors' 20 ms latency and the 5 ms mean age of the
100 Hz hold, the loop delay is the design's 80 ms (``extra_delay_s`` adds to the elevator's, for
the margin tests of the longitudinal loop).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from f16_fcs.fcs import FlightControlSystem, PilotInput
from f16_fcs.schedule import GainSchedule
from f16_fcs.supervisor import Supervisor, lost_inputs
from f16_plant.plant import OUTPUT_NAMES
from f16_plant.sensors import SAMPLE_NAMES
from f16_plant.simulation import TRANSPORT_S, WARMUP_S, PlantSimulation
from f16_plant.state import STATE_NAMES
from f16_plant.transport import MAX_INPUT_AGE_S, SampleHold, TransportLink

from f16_sim.scenario import Scenario

__all__ = ["RECORD_EXTRA", "TRANSPORT_S", "RunResult", "run", "pilot_inputs"]
RECORD_EXTRA = ("t_s", "nz_cmd_g", "nz_target_g", "throttle_cmd", "elevator_cmd_rad", "aileron_cmd_rad",
                "rudder_cmd_rad", "input_faults", "elevator_saturated", "autothrottle_on", "nz_cmd_limited_g",
                "protection_active", "schedule_out_of_range", "alpha_hat_rad",
                "alpha_used_rad", "alpha_model_rad", "aoa_residual_rad", "vane_failed", "vane_suspect",
                "failsafe")


@dataclass
class RunResult:
    """Time histories at the controller rate: ``signals[name]`` for every plant output (truth),
    state, sensor sample as the sensors gave it (prefix ``meas_``; the alpha the law flew is
    ``alpha_used_rad``) and ``RECORD_EXTRA``; ``aborted`` names why a run
    stopped early (an envelope limit), empty if it ran to the end."""

    scenario: Scenario
    signals: dict[str, np.ndarray]
    aborted: str = ""
    trim: dict = field(default_factory=dict)
    wall_time_s: float = math.nan
    plant_flags: int = 0             # every soft status bit of the plant set in the flight

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]


def run(sc: Scenario, schedule: GainSchedule | None = None, *, progress=None,
        compiled: bool = True) -> RunResult:
    """Fly ``sc``; ``progress`` is an optional callable(fraction) for a progress bar. With
    ``compiled`` (default) the flight after the engagement frame is flown by
    ``f16_sim.compiled_loop`` where it applies (``compiled_loop.eligible``): the same bits, faster."""
    import time

    from f16_sim import compiled_loop
    t_wall = time.perf_counter()
    fcs = FlightControlSystem(schedule, xcg=sc.xcg, weight_factor=sc.weight_factor)
    fcs.lon.gain_scale = sc.gain_scale
    frame = fcs.cfg.dt_s
    dt = sc.plant_dt_s
    link, hold = TransportLink(sc.transport, sc.seed), SampleHold()
    warm_ns, dt_ns = round(WARMUP_S * 1e9), round(dt * 1e9)

    def deliver(t_s: float, sensors) -> None:          # the plant node's sensor link, message for message
        now = round(t_s * 1e9) + warm_ns
        link.offer_update(t_s, now, sensors, dt_ns)
        for name, meas_ns, v in link.due(now):
            hold.put(name, meas_ns, v)

    sim = PlantSimulation(altitude_m=sc.altitude_m, airspeed_mps=sc.airspeed_mps, gamma_rad=sc.gamma_rad,
                          xcg=sc.xcg, weight_factor=sc.weight_factor, dt_s=dt, frame_s=frame, seed=sc.seed,
                          faults=sc.faults, noise=sc.noise, extra_elevator_delay_s=sc.extra_delay_s,
                          dispersion=sc.uncertainty, on_update=deliver)
    tr, ratio = sim.trim, sim.ratio
    n_steps = int(round(sc.duration_s / dt))
    est = None
    if sc.estimator is not None:
        from f16_estimator.estimator import AoaEstimator, load_estimator_settings
        est = AoaEstimator(load_estimator_settings(**sc.estimator), frame, sim.params)
    sup = Supervisor(fcs, trim_elevator_rad=tr.elevator_rad, trim_throttle=tr.throttle,
                     use_estimator=est is not None)
    t_grid = np.arange(0, n_steps, ratio) * dt
    arrays = pilot_arrays(sc, t_grid, tr.throttle)
    pilots = pilot_inputs(sc, t_grid, tr.throttle, arrays)
    fast = compiled and compiled_loop.eligible(sc)
    n_rec = len(t_grid)
    rec_y = np.full((n_rec, len(OUTPUT_NAMES)), np.nan)
    rec_x = np.full((n_rec, len(STATE_NAMES)), np.nan)
    rec_s = np.full((n_rec, len(SAMPLE_NAMES)), np.nan)
    rec_e = np.full((n_rec, len(RECORD_EXTRA)), np.nan)
    j = 0
    for i in range(n_steps):
        t = i * dt
        if i % ratio == 0:
            now = round(sim.t_s * 1e9) + warm_ns
            stale = hold.stale(now, MAX_INPUT_AGE_S)        # what the link lost (a transport fault)
            sample = hold.sample(stale)
            eo = est.step(sample) if est is not None else None
            pilot = pilots(j)
            lost = lost_inputs(stale, use_estimator=est is not None)
            out = sup.frame(t, sample, lost, pilot, eo.alpha_used_rad if eo is not None else math.nan)
            sim.command(t, out.command)
            rec_y[j], rec_x[j], rec_s[j] = sim.y, sim.x, sim.sensors.sample()   # meas_*: as measured
            record = out.record or (pilot.nz_cmd_g, math.nan, *out.command, 0, False, pilot.autothrottle,
                                    math.nan, 0, 0)
            rec_e[j] = (t, *record, *aoa_record(eo), bool(out.failsafe))
            j += 1
            if progress is not None and j % 500 == 0:
                progress(j / n_rec)
        if fast:
            j = compiled_loop.fly(sim, fcs, hold, est, arrays, (rec_y, rec_x, rec_s, rec_e), j, n_steps,
                                  warm_ns, progress)
            break
        if not sim.advance():
            break
    signals = {"t_s": t_grid[:j]}
    for k, n in enumerate(OUTPUT_NAMES):
        signals[n] = rec_y[:j, k]
    for k, n in enumerate(STATE_NAMES):
        signals["state_" + n] = rec_x[:j, k]
    for k, n in enumerate(SAMPLE_NAMES):
        signals["meas_" + n] = rec_s[:j, k]
    for k, n in enumerate(RECORD_EXTRA[1:], start=1):
        signals[n] = rec_e[:j, k]
    trim_info = {"alpha_rad": tr.alpha_rad, "elevator_rad": tr.elevator_rad, "throttle": tr.throttle,
                 "qbar_pa": tr.qbar_pa, "mach": tr.mach, "nz_g": tr.nz_g}
    return RunResult(sc, signals, sim.aborted, trim_info, time.perf_counter() - t_wall, sim.flags_seen)



def pilot_arrays(sc: Scenario, t_grid: np.ndarray, trim_throttle: float) -> dict:
    """The scenario's pilot inputs on the frame times ``t_grid`` (s) as arrays: ``nz_cmd_g`` (g),
    ``force`` (N; None when the scenario flies no stick force), ``roll_rate_cmd_rps``, ``throttle``
    (0..1), ``autothrottle`` (bool) and the scalar ``speed_ref_mps`` (m/s or None)."""
    t_grid = np.atleast_1d(np.asarray(t_grid, dtype=float))
    return {"nz_cmd_g": sc.channel("nz_cmd_g", t_grid),
            "force": sc.channel("stick_force_n", t_grid) if sc.uses("stick_force_n") else None,
            "roll_rate_cmd_rps": sc.channel("roll_rate_cmd_rps", t_grid),
            "throttle": trim_throttle + sc.channel("throttle", t_grid),
            "autothrottle": t_grid >= sc.autothrottle_on_s, "speed_ref_mps": sc.speed_ref_mps}


def pilot_inputs(sc: Scenario, t_grid: np.ndarray, trim_throttle: float, arrays: dict | None = None):
    """The scenario's pilot inputs on the frame times ``t_grid`` (s): a function frame index ->
    ``PilotInput`` (the same arithmetic for the whole grid or one frame at a time)."""
    a = arrays or pilot_arrays(sc, t_grid, trim_throttle)
    nz_cmd, force, roll, thr, at_on = (a[k] for k in ("nz_cmd_g", "force", "roll_rate_cmd_rps", "throttle",
                                                      "autothrottle"))

    def at(j: int) -> PilotInput:
        return PilotInput(nz_cmd_g=float(nz_cmd[j]), stick_force_n=None if force is None else float(force[j]),
                          roll_rate_cmd_rps=float(roll[j]), throttle=float(thr[j]),
                          autothrottle=bool(at_on[j]), speed_ref_mps=a["speed_ref_mps"])
    return at


def aoa_record(eo) -> tuple:
    """RECORD_EXTRA's estimator entries (NaN when the law flies the vane)."""
    if eo is None:
        return (np.nan,) * 6
    return (eo.alpha_hat_rad, eo.alpha_used_rad, eo.alpha_model_rad, eo.residual_rad, eo.vane_failed,
            eo.vane_suspect)
