"""Campaign throughput (issue 14): one dispersed 30-s campaign flight in this process (the
closed loop's real-time factor per core, trim and set-up included), and N flights of the default
campaign as tasks on a Dask LocalCluster, with the parallel speed-up and the projected wall time
of the default campaign's 1 000 flights, all measured in the same run; with ``jsbsim`` installed
(a bench-only dependency) JSBSim's F-16 (its own FCS) flying 30 s in the same run, as a ratio.

    .venv/bin/python bench/bench_campaign.py                 # 40 flights on the cluster
    .venv/bin/python bench/bench_campaign.py --flights 200 --workers 2
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

os.environ.update({"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"})


def serial(c, n: int) -> list[float]:
    from f16_sim.campaign import fly_run

    runs = c.runs()                                        # the flights, alternating
    fly_run(runs[0], c.duration_s)                         # numba caches, the schedule
    out = []
    for r in runs[1:n + 1]:
        t = time.perf_counter()
        row = fly_run(r, c.duration_s)
        if row["status"] == "ok":
            out.append(time.perf_counter() - t)
    return out


def jsbsim_f16(duration_s: float) -> float | None:
    """Wall time of a 30-s JSBSim F-16 flight at 120 Hz (level trim at 15 000 ft, 500 ft/s),
    or None when jsbsim is not installed."""
    try:
        import jsbsim
    except ImportError:
        return None
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    fdm.load_model("f16")
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"], fdm["ic/gamma-deg"] = 15000.0, 500.0, 0.0
    fdm.run_ic()
    fdm["propulsion/engine/set-running"] = 1
    fdm.do_trim(1)
    t = time.perf_counter()
    while fdm.get_sim_time() < duration_s:
        fdm.run()
    return time.perf_counter() - t


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flights", type=int, default=40, help="flights on the cluster (default: %(default)s)")
    ap.add_argument("--workers", type=int, default=None, help="cluster workers (default: one per core)")
    ap.add_argument("--serial", type=int, default=6,
                    help="flights timed in this process (default: %(default)s)")
    a = ap.parse_args()
    from dask.distributed import Client
    from f16_sim.campaign import LINEAR, load_campaign, local_cluster, run_campaign

    c = load_campaign("default")
    c = dataclasses.replace(c, scenarios=tuple(s for s in c.scenarios if s != LINEAR))   # flights only
    dur = c.duration_s or 30.0
    times = serial(c, a.serial)
    med = statistics.median(times)
    print(f"one campaign flight in this process: {med:.2f} s median of {len(times)} "
          f"(30 s flown: real-time factor {dur / med:.0f} per core, trim and set-up included)")
    small = dataclasses.replace(c, samples=max(1, a.flights // len(c.scenarios)))
    with tempfile.TemporaryDirectory() as d, local_cluster(a.workers) as cl, Client(cl) as client:
        n_w = len(client.scheduler_info(n_workers=-1)["workers"])
        client.run(lambda: __import__("f16_sim.campaign").campaign._shipped_schedule())   # warm the workers
        t = time.perf_counter()
        counts = run_campaign(small, Path(d), client, progress=False)
        wall = time.perf_counter() - t
    rate = counts["flown"] / wall
    print(f"{counts['flown']} flights (both scenarios) on {n_w} Dask workers: {wall:.1f} s wall, "
          f"{rate:.2f} flights/s; speed-up over one process {rate * med:.2f}x (of {n_w})")
    print(f"projected for the default campaign's {c.samples * len(c.scenarios)} flights (the linear "
          "criteria aside): "
          f"{c.samples * len(c.scenarios) / rate:.0f} s wall (target <= 120 s)")
    js = jsbsim_f16(dur)
    if js is None:
        print("JSBSim: not installed (pip install jsbsim, a bench-only dependency) - no ratio")
    else:
        print(f"JSBSim F-16 (its own FCS), 30 s at 120 Hz: {js:.3f} s, real-time factor {dur / js:.0f}; "
              f"this project's closed loop per flight is {med / js:.1f}x JSBSim's time")
        print(f"campaign throughput: {rate:.2f} flights/s here against {n_w / js:.0f} flights/s for "
              f"JSBSim on {n_w} cores at its single-flight speed: {n_w / js / rate:.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
