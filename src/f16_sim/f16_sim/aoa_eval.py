"""Evaluation of the AoA estimator in the nonlinear closed loop (issue 5).

The estimator runs with a 5 % error in its Z-force coefficient (``cz_scale`` 1.05) and the
default sensor noise and biases. Manoeuvres: a 1 -> 5 g pull-up (3 000 m, 190 m/s, Mach 0.58), Nz steps and
doublets, a 60-deg-bank turn, a speed sweep; vane faults (stuck, 10 deg bias step, 10 deg/s
runaway, 3 deg noise burst, dropout) injected mid-manoeuvre, each paired with the same flight
without the fault (for the Nz transient at the switchover). Metrics per run: RMS and peak of
alpha_hat - alpha (whole run; and after the fault), of the AoA fed to the law after the
detection, detection latency, false alarms, Nz transient. ``nominal_flights`` are 30 min of
manoeuvring without faults, for the false-alarm count.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from f16_fcs.schedule import GainSchedule

from f16_sim.runner import RunResult, run
from f16_sim.scenario import Scenario, parse

EST = {"cz_scale": 1.05}
FAULT_T = 4.0
FAULTS = {"stuck": 0.0, "bias": math.radians(10.0), "runaway": math.radians(10.0),
          "noise": math.radians(3.0), "dropout": 0.0}


def _sc(name, desc, h, v, inputs, duration, faults=(), roll=()):
    return parse({"schema_version": 1, "name": name, "description": desc, "duration_s": duration,
                  "initial": {"altitude_m": h, "airspeed_mps": v}, "inputs": list(inputs) + list(roll),
                  "faults": list(faults), "estimator": EST, "sensors": {"seed": 11}})


def manoeuvres() -> dict[str, Scenario]:
    """The evaluation manoeuvres without faults."""
    pull = [{"channel": "nz_cmd_g", "kind": "ramp", "start_s": 2.0, "duration_s": 3.0, "amplitude": 4.0},
            {"channel": "nz_cmd_g", "kind": "step", "start_s": 7.0, "amplitude": -4.0}]
    steps = [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0, "duration_s": 4.0, "amplitude": 1.0},
             {"channel": "nz_cmd_g", "kind": "doublet", "start_s": 7.0, "duration_s": 1.0, "amplitude": 1.0}]
    turn_roll = [{"channel": "roll_rate_cmd_rps", "kind": "pulse", "start_s": 1.0, "duration_s": 2.0,
                  "amplitude": math.radians(30.0)},
                 {"channel": "roll_rate_cmd_rps", "kind": "pulse", "start_s": 9.0, "duration_s": 2.0,
                  "amplitude": math.radians(-30.0)}]
    turn_nz = [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 2.5, "duration_s": 7.0, "amplitude": 1.0}]
    sweep = [{"channel": "throttle", "kind": "ramp", "start_s": 1.0, "duration_s": 20.0, "amplitude": 0.4}]
    return {
        "pullup_1to5g": _sc("pullup_1to5g", "1 -> 5 g pull-up, 3 000 m, 190 m/s", 3000.0, 190.0, pull, 12.0),
        "nz_steps": _sc("nz_steps", "1 g pulse and doublet, 4 572 m, 152 m/s", 4572.0, 152.4, steps, 12.0),
        "turn_60deg": _sc("turn_60deg", "60 deg bank level turn, 3 000 m, 190 m/s", 3000.0, 190.0,
                          turn_nz, 14.0, roll=turn_roll),
        "speed_sweep": _sc("speed_sweep", "throttle ramp, 3 000 m from 150 m/s", 3000.0, 150.0, sweep, 25.0),
    }


def with_fault(sc: Scenario, kind: str, t_s: float = FAULT_T) -> Scenario:
    from f16_plant.sensors import Fault
    return replace(sc, name=f"{sc.name}_{kind}", faults=(Fault("alpha_rad", kind, t_s, value=FAULTS[kind]),))


def nominal_flights(total_s: float = 1800.0, each_s: float = 40.0) -> list[Scenario]:
    """30 min of manoeuvring without faults, as 45 flights of 40 s from trim (an Nz-command law
    holds the flight path, so without a pilot model one long flight drifts away in altitude):
    each a +-1 g doublet, a 30-deg-bank turn (Nz +0.155 g) and a 1 g pulse, at one of three
    conditions, with its own noise seed."""
    conds = [(3000.0, 190.0), (4572.0, 180.0), (6096.0, 185.0)]      # Mach 0.58, 0.56, 0.59 (TP-1538: < 0.6)
    out = []
    for k in range(int(total_s // each_s)):
        h, v = conds[k % 3]
        ins = [{"channel": "nz_cmd_g", "kind": "doublet", "start_s": 2.0, "duration_s": 1.0,
                "amplitude": 1.0},
               {"channel": "roll_rate_cmd_rps", "kind": "pulse", "start_s": 8.0, "duration_s": 1.0,
                "amplitude": math.radians(30.0 if k % 2 else -30.0)},
               {"channel": "nz_cmd_g", "kind": "pulse", "start_s": 8.5, "duration_s": 8.0,
                "amplitude": 0.155},
               {"channel": "roll_rate_cmd_rps", "kind": "pulse", "start_s": 16.0, "duration_s": 1.0,
                "amplitude": math.radians(-30.0 if k % 2 else 30.0)},
               {"channel": "nz_cmd_g", "kind": "pulse", "start_s": 24.0, "duration_s": 4.0, "amplitude": 1.0}]
        sc = _sc(f"nominal_{k:02d}", f"nominal manoeuvring {k}, {h:.0f} m, {v:.0f} m/s", h, v, ins, each_s)
        out.append(replace(sc, seed=100 + k, autothrottle_on_s=0.0, speed_ref_mps=v))
    return out


def _rms(x):
    x = x[np.isfinite(x)]
    return float(np.sqrt(np.mean(x ** 2))) if len(x) else math.nan


def _peak(x):
    x = x[np.isfinite(x)]
    return float(np.max(np.abs(x))) if len(x) else math.nan


def aoa_metrics(r: RunResult, ref: RunResult | None = None, fault_t_s: float | None = None) -> dict:
    """Estimator metrics of a run (degrees, seconds, g); ``ref`` the same flight without fault."""
    t = r["t_s"]
    a = r["alpha_rad"]
    e_hat = np.degrees(r["alpha_hat_rad"] - a)
    e_used = np.degrees(r["alpha_used_rad"] - a)
    k = t > 1.0                                          # after the filter's start-up
    m = {"aborted": r.aborted, "alpha_max_deg": math.degrees(float(np.max(a))),
         "est_rms_deg": _rms(e_hat[k]), "est_peak_deg": _peak(e_hat[k])}
    failed = r["vane_failed"] > 0
    m["declared"] = bool(failed.any())
    if fault_t_s is not None:
        after = t >= fault_t_s
        m["est_rms_after_fault_deg"] = _rms(e_hat[after])
        m["est_peak_after_fault_deg"] = _peak(e_hat[after])
        if failed.any():
            td = float(t[np.argmax(failed)])
            m["detection_latency_s"] = td - fault_t_s
            m["used_rms_after_detection_deg"] = _rms(e_used[t >= td])
            m["used_peak_after_detection_deg"] = _peak(e_used[t >= td])
            if ref is not None:
                n = min(len(t), len(ref["t_s"]))
                w = (t[:n] >= td) & (t[:n] <= td + 3.0)
                m["nz_transient_g"] = float(np.max(np.abs(r["nz_g"][:n][w] - ref["nz_g"][:n][w])))
        else:
            m["detection_latency_s"] = math.inf
    else:
        m["false_alarm"] = bool(failed.any())
    return m


def evaluate(schedule: GainSchedule | None = None, *, long: bool = True, progress=None) -> dict:
    """Every manoeuvre healthy, the pull-up with each fault, the 30-min nominal flight."""
    out, runs = {}, {}
    ms = manoeuvres()
    jobs = [(n, sc, None) for n, sc in ms.items()]
    jobs += [(f"pullup_1to5g_{k}", with_fault(ms["pullup_1to5g"], k), "pullup_1to5g") for k in FAULTS]
    jobs += [(f"nz_steps_{k}", with_fault(ms["nz_steps"], k, 2.0), "nz_steps") for k in ("bias", "stuck")]
    for name, sc, ref in jobs:
        r = run(sc, schedule)
        runs[name] = r
        ft = sc.faults[0].start_s if sc.faults else None
        out[name] = aoa_metrics(r, runs.get(ref), ft)
        if progress:
            progress(name)
    if long:
        alarms, flown, worst = 0, 0.0, 0.0
        flights = nominal_flights()
        for sc in flights:
            r = run(sc, schedule)
            m = aoa_metrics(r)
            alarms += int(m["false_alarm"])
            flown += float(r["t_s"][-1]) + 0.01
            worst = max(worst, float(np.nanmax(np.abs(r["aoa_residual_rad"]))))
            if progress:
                progress(sc.name)
        out["nominal_30min"] = {"flights": len(flights), "flown_s": flown, "false_alarms": alarms,
                                "max_abs_residual_deg": math.degrees(worst), "false_alarm": alarms > 0}
    return {"metrics": out, "runs": runs}


def bias_settling_s(tau_s: float, bias_rad_s: float = math.radians(0.2), dt_s: float = 0.01,
                    limit_rad: float = math.radians(0.2), zeta: float | None = None) -> float:
    """Time after which the 2nd-order filter's error stays below ``limit_rad`` with a constant
    rate bias (true alpha constant); ``zeta`` default: the shipped estimator setting."""
    from f16_estimator.estimator import load_estimator_settings
    from f16_estimator.filter import ComplementaryFilter
    z = load_estimator_settings().zeta if zeta is None else zeta
    f = ComplementaryFilter(tau_s, dt_s, order=2, zeta=z)
    f.reset(0.0)
    e = np.array([f.step(0.0, bias_rad_s) for _ in range(int(120.0 / dt_s))])
    bad = np.nonzero(np.abs(e) >= limit_rad)[0]
    return 0.0 if not len(bad) else (bad[-1] + 1) * dt_s


def tau_sweep(schedule: GainSchedule | None = None, taus=(0.3, 0.5, 1.0, 2.0, 3.0, 10.0)) -> dict:
    """The blending constant by sweep (design-reference.md sec. 6.3): for each tau, the
    estimate's RMS error through the vane-bias failure in the pull-up and the 2nd-order filter's
    settling with a 0.2 deg/s rate bias. The choice: the tau of least RMS among those that
    settle within 10 s."""
    base = with_fault(manoeuvres()["pullup_1to5g"], "bias")
    rows = {}
    for tau in taus:
        sc = replace(base, estimator={"cz_scale": 1.05, "tau_s": tau})
        m = aoa_metrics(run(sc, schedule), None, 4.0)
        rows[tau] = {"est_rms_deg": m["est_rms_deg"], "est_peak_deg": m["est_peak_deg"],
                     "bias_settling_s": bias_settling_s(tau)}
    ok = [t for t, r in rows.items() if r["bias_settling_s"] <= 10.0]
    return {"rows": rows, "chosen_tau_s": min(ok, key=lambda t: rows[t]["est_rms_deg"]) if ok else None}
