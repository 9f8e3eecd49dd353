"""Benchmark of the offline design: per-candidate analysis, one point, the full envelope.

Run from the repository root::

    .venv/bin/python bench/bench_design.py [--jobs N] [--quick]

Prints the time of one tuning candidate (synthesis + LQRy + quick analysis), one full point
design (every candidate + the final full analysis), and the wall time of the whole envelope
(default grid and config, N worker processes; target <= 60 s on 2 cores for >= 100 points),
with its ratio to the target. Nothing is written.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

from f16_design.config import load_design_config
from f16_design.design import candidates, design_candidate, design_point, plant_at
from f16_design.grid import GridPoint
from f16_design.run import run_design

from f16_plant import nominal

TARGET_S = 60.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2, help="worker processes for the envelope (default 2)")
    ap.add_argument("--quick", action="store_true", help="skip the full-envelope run")
    args = ap.parse_args()
    cfg = load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    pt = GridPoint(4572.0, 0.473, 0.30, 1.0)
    _, plant, plant_an = plant_at(pt)
    cands = candidates(cfg)
    design_candidate(plant, cfg, cands[0], full=False, analysis_plant=plant_an)   # warm-up
    t = []
    for c in cands:
        t0 = time.perf_counter()
        design_candidate(plant, cfg, c, full=False, analysis_plant=plant_an)
        t.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    design_candidate(plant, cfg, cands[0], full=True, analysis_plant=plant_an)
    full = time.perf_counter() - t0
    t0 = time.perf_counter()
    design_point(pt, cfg)
    one = time.perf_counter() - t0
    print(f"machine: {os.cpu_count()} CPUs")
    print(f"tuning candidate (synthesis, LQRy, margins, modes): median {statistics.median(t) * 1e3:.1f} ms "
          f"over {len(t)}")
    print(f"full analysis of one law (+ disk margin, step):     {full * 1e3:.1f} ms")
    print(f"one point design ({len(cands)} candidates + final):      {one:.2f} s")
    if args.quick:
        return
    run = run_design(jobs=args.jobs, progress=False)
    n = len(run.designs)
    print(f"full envelope: {n} points designed with --jobs {args.jobs}: design {run.design_time_s:.1f} s, "
          f"total (trim grid + design + schedule + cell checks) {run.wall_time_s:.1f} s; "
          f"{n / run.design_time_s:.2f} points/s; total / target {run.wall_time_s / TARGET_S:.2f} "
          f"(target {TARGET_S:.0f} s)")


if __name__ == "__main__":
    main()
