"""Benchmark of the clearance of the flown schedule (issue 11): 300 seeded points inside the
envelope, analysed with the interpolated law, serial (1 process) and with N worker processes,
in the same run. Prints the wall times, the points per second and the ratios to the 120 s target
and to the serial run. Nothing is written.

    .venv/bin/python bench/bench_clearance.py [--points 300] [--jobs 2]
"""

from __future__ import annotations

import argparse
import dataclasses
import time

from f16_design.clearance import run_clearance
from f16_design.config import load_design_config
from f16_fcs.schedule import DEFAULT_SCHEDULE

from f16_plant import nominal

TARGET_S = 120.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=int, default=300)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    cfg = load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    st = dataclasses.replace(cfg.clearance, points=args.points)
    times = {}
    for jobs in (1, args.jobs):
        t0 = time.perf_counter()
        r = run_clearance(DEFAULT_SCHEDULE, cfg, st, jobs=jobs, progress=False)
        times[jobs] = time.perf_counter() - t0
        n_in = len(r.inside)
        print(f"jobs {jobs}: {n_in} points inside ({len(r.points)} drawn) in {times[jobs]:.1f} s, "
              f"{n_in / times[jobs]:.1f} points/s, {sum(p.passed for p in r.inside)} meet every requirement")
    print(f"{args.jobs} processes vs the {TARGET_S:.0f} s target: {times[args.jobs] / TARGET_S:.3f}; "
          f"speed-up over 1 process: {times[1] / times[args.jobs]:.2f}x")


if __name__ == "__main__":
    main()
