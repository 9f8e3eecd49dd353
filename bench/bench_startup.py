"""Benchmark of the start-up of the graph's processes: the import of each node module and of the
launcher in a fresh interpreter (one math-library thread), as shipped and with python-control
imported first (what every one of them paid before ``f16_plant.linearize`` imported it on first
use, 2026-12-23), alternating, in the same run. Prints the medians and their ratio. Nothing is
written.

    .venv/bin/python bench/bench_startup.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

MODULES = ("f16_nodes.plant_node", "f16_nodes.controller_node", "f16_nodes.estimator_node",
           "f16_nodes.scenario_node", "f16_bringup.recorder_node", "f16_bringup.launcher")
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")


def import_s(code: str) -> float:
    """Wall time (s) of ``python -c code`` in a fresh interpreter."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], env=ENV, check=True)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    import_s("import f16_plant")                       # numba's cache checked once, outside the timing
    print(f"{'module':28s} {'shipped (s)':>12s} {'with control (s)':>17s} {'ratio':>6s}")
    tot_new = tot_old = 0.0
    for m in MODULES:
        new, old = [], []
        for _ in range(args.repeats):
            new.append(import_s(f"import {m}"))
            old.append(import_s(f"import control, {m}"))
        a, b = statistics.median(new), statistics.median(old)
        tot_new, tot_old = tot_new + a, tot_old + b
        print(f"{m:28s} {a:12.2f} {b:17.2f} {b / a:6.2f}")
    print(f"{'all six (one flight)':28s} {tot_new:12.2f} {tot_old:17.2f} {tot_old / tot_new:6.2f}")


if __name__ == "__main__":
    main()
