"""The report of a SIL flight, from its bag: the bag's per-topic counts against what the nodes
published, the measured sensor latency (log time - stamp), the flight metrics of the offline
runner (``f16_sim.metrics``) and, when the law flew the estimator, the AoA metrics
(``f16_sim.aoa_eval``); the time-history figure (Nz command vs response, AoA true / vane /
estimate, surfaces)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from f16_sim.aoa_eval import aoa_metrics
from f16_sim.metrics import run_metrics
from f16_sim.plots import plot_run
from f16_sim.runner import RunResult
from f16_sim.scenario import Scenario

from f16_bringup.bag import bag_counts, flight_signals, read_bag, sensor_latency
from f16_plant import nominal

FAILSAFE_MAX_FRACTION = 0.10   # a flight that held failsafe longer than this did not fly the law


def flight_problems(failsafe_frames: int, frames: int, plant: dict | None) -> list[str]:
    """Why a flight that completed still did not fly the law (empty: it did): no command ever
    applied, commands dropped or rejected by the plant, failsafe held for more than
    ``FAILSAFE_MAX_FRACTION`` of the frames."""
    out = []
    if plant is not None:
        if plant.get("applied_commands", 0) == 0:
            out.append("the plant applied no command at all")
        for k in ("dropped_commands", "rejected_commands"):
            if plant.get(k, 0):
                out.append(f"the plant {k.split('_')[0]} {plant[k]} commands")
    if frames and failsafe_frames > FAILSAFE_MAX_FRACTION * frames:
        out.append(f"the controller held failsafe in {failsafe_frames} of {frames} frames "
                   f"(more than {FAILSAFE_MAX_FRACTION:.0%})")
    return out


EXTERNAL_INPUT_TOPICS = ("/plant/inject",)   # also written from outside the graph, by design


def counts_match(published: dict[str, int], in_bag: dict[str, int]) -> bool:
    """Every message the graph's nodes published is in the bag: equal counts per topic, except
    on ``EXTERNAL_INPUT_TOPICS``, where a user's own injections add to the nodes' (bag >=
    published). Topics no node counts (e.g. /rosout) are not compared."""
    return all(in_bag.get(t, 0) >= p if t in EXTERNAL_INPUT_TOPICS else in_bag.get(t, 0) == p
               for t, p in published.items())


def timing_lines(plant_stats: dict) -> list[str]:
    """The wall-clock timing the plant measured (``f16_nodes.node_util.timing_stats``): frame
    period and frame-tick-to-command latency, median / p99 / max in ms. In real-time mode these
    are the control loop's jitter and latency; in lockstep, how fast the graph ran."""
    rows = [("frame period (tick to tick)", "frame_interval"), ("frame tick to command", "command_latency")]
    if not any(f"{key}_median_s" in plant_stats for _, key in rows):
        return []
    out = ["", "| plant: wall-clock timing | median (ms) | p99 (ms) | max (ms) |", "|---|---|---|---|"]
    for label, key in rows:
        v = [1e3 * float(plant_stats.get(f"{key}_{q}_s", math.nan)) for q in ("median", "p99", "max")]
        out.append(f"| {label} | {v[0]:.2f} | {v[1]:.2f} | {v[2]:.1f} |")
    return out


def write_report(
    bag: Path, sc: Scenario, out: Path, *, published: dict[str, int] | None = None, wall_s: float = math.nan,
    plant_stats: dict | None = None,
) -> dict:
    msgs = read_bag(bag)
    r = RunResult(sc, flight_signals(msgs), wall_time_s=wall_s)
    m = run_metrics(r, nominal().elevator.rate_rad_s)
    vane_faults = [f.start_s for f in sc.faults if f.channel == "alpha_rad"]
    if np.any(np.isfinite(r["alpha_hat_rad"])):
        m |= {"aoa_" + k: v for k, v in aoa_metrics(r, fault_t_s=min(vane_faults, default=None)).items()}
    m["failsafe_frames"] = int(np.nansum(r["failsafe"]))
    lat = sensor_latency(msgs)
    m["sensor_latency_s"] = {
        t: {
            "median": float(np.median(v)),
            "p99": float(np.percentile(v, 99)),
            "min": float(v.min()),
            "max": float(v.max()),
        }
        for t, v in lat.items()
        if len(v)
    }
    counts = bag_counts(bag)
    pub = published or {}
    rows = {t: (pub.get(t), counts.get(t, 0)) for t in sorted(set(pub) | set(counts))}
    match = counts_match(pub, counts)
    m["counts"] = {t: {"published": p, "bag": b} for t, (p, b) in rows.items()}
    out.mkdir(parents=True, exist_ok=True)
    png = plot_run(r, out / "flight.png")
    (out / "metrics.json").write_text(json.dumps(m, indent=1, default=float))
    lines = [
        f"# SIL flight {sc.name}",
        "",
        sc.description,
        "",
        "| topic | published | in bag |",
        "|---|---|---|",
    ]
    lines += [f"| `{t}` | {'-' if p is None else p} | {b} |" for t, (p, b) in rows.items()]
    lines += ["", "| sensor topic | latency median (ms) | p99 (ms) |", "|---|---|---|"]
    lines += [
        f"| `{t}` | {1e3 * v['median']:.1f} | {1e3 * v['p99']:.1f} |"
        for t, v in m["sensor_latency_s"].items()
    ]
    keys = [
        "nz_min_g",
        "nz_max_g",
        "max_abs_nz_error_g",
        "alpha_max_deg",
        "vt_min_mps",
        "elevator_rate_limited_longest_s",
        "input_faults_frames",
        "failsafe_frames",
        "aoa_declared",
        "aoa_detection_latency_s",
        "aoa_used_peak_after_detection_deg",
        "aoa_est_rms_deg",
        "real_time_factor",
    ]
    keys += sorted(k for k in m if k.startswith("step@"))
    lines += ["", "| metric | value |", "|---|---|"]
    lines += [
        f"| {k} | {m[k]:.4g} |" if isinstance(m[k], float) else f"| {k} | {m[k]} |" for k in keys if k in m
    ]
    if plant_stats is not None:
        lines += ["", "| plant: commands | count |", "|---|---|"]
        kinds = ("applied_commands", "rejected_commands", "dropped_commands", "replayed_commands",
                 "after_end_commands")
        lines += [f"| {k[:-len('_commands')].replace('_', ' ')} | {plant_stats.get(k, 0)} |" for k in kinds]
        if published and "/fcs/actuator_cmd" in published:     # sent, but never reached the plant
            missing = published["/fcs/actuator_cmd"] - sum(plant_stats.get(k, 0) for k in kinds)
            lines.append(f"| sent by the controller, not received | {missing} |")
        lines += timing_lines(plant_stats)
        m["timing_wall_s"] = {k: v for k, v in plant_stats.items() if k.endswith("_s")}
    problems = flight_problems(m["failsafe_frames"], len(r["t_s"]), plant_stats)
    m["problems"] = problems
    lines += [f"\n**This flight did not fly the law: {p}.**" for p in problems]
    lines += ["", f"counts match: {'yes' if match else 'NO'}; figure {png.name}; bag {bag}"]
    text = "\n".join(lines) + "\n"
    (out / "summary.md").write_text(text)
    return {"metrics": m, "counts_match": match, "text": text, "problems": problems}
