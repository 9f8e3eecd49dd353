"""Benchmark of the offline closed loop: plant 5 ms RK4 + sensors + 100 Hz flight control.

Run from the repository root::

    .venv/bin/python bench/bench_closed_loop.py [--duration-s 60]

Prints, for a stick-input flight at 15 000 ft / 500 ft/s, all measured in the same run:
- the real-time factor per core of the compiled loop (``f16_sim.compiled_loop``, the runner's
  default; issue 14 item 5 target >= 500, goal 1 000) and of the Python path, and their ratio;
- the same flown by JSBSim's F-16 with its own FCS (``pip install jsbsim``, bench only), as a ratio;
- the compiled loop beside a busy process with multi-threaded BLAS (slow-down, issue 12 <= 2x);
- the per-call cost of the Python path's parts, after a warm-up run.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import time

import numpy as np
from f16_fcs.fcs import FlightControlSystem, PilotInput
from f16_plant.plant import evaluate, rk4_step
from f16_plant.sensors import SensorSuite
from f16_plant.threads import limit_math_threads
from f16_sim.runner import run
from f16_sim.scenario import parse

from f16_fcs import load_schedule
from f16_plant import nominal, trim

TARGET = 500.0
BUSY = "import numpy as np\na = np.random.rand(400, 400)\nwhile True:\n    a = np.tanh(a @ a)\n"


def per_call_us(fn, n: int) -> float:
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration-s", type=float, default=60.0, help="simulated time per run (default 60)")
    args = ap.parse_args()
    limit_math_threads()
    gs = load_schedule()
    sc = parse({"schema_version": 1, "name": "bench", "duration_s": args.duration_s,
                "initial": {"altitude_m": 4572.0, "airspeed_mps": 152.4},
                "inputs": [{"channel": "nz_cmd_g", "kind": "doublet", "start_s": 1.0, "duration_s": 1.0,
                            "amplitude": 0.5}]})
    run(sc, gs)
    run(sc, gs, compiled=False)
    w = min(run(sc, gs).wall_time_s for _ in range(5))
    wp = min(run(sc, gs, compiled=False).wall_time_s for _ in range(3))
    print(f"{args.duration_s:.0f}-s flight (plant 5 ms RK4, sensors, law 100 Hz; trim and set-up included), "
          f"best of 5 / 3:\n  compiled loop: wall {w:.3f} s, real-time factor {args.duration_s / w:.0f} "
          f"per core "
          f"(target {TARGET:.0f}: ratio {args.duration_s / w / TARGET:.2f})\n"
          f"  Python path:   wall {wp:.3f} s, real-time factor {args.duration_s / wp:.0f} "
          f"(the compiled loop is {wp / w:.1f}x faster, same bits)")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from bench_campaign import jsbsim_f16

    js = min((jsbsim_f16(args.duration_s) or math.nan) for _ in range(3))
    if math.isnan(js):
        print("  JSBSim: not installed (pip install jsbsim, a bench-only dependency) - no ratio")
    else:
        print(f"  JSBSim F-16 with its FCS (120 Hz): wall {js:.3f} s, real-time factor "
              f"{args.duration_s / js:.0f}; the compiled loop takes {w / js:.2f}x JSBSim's time")
    busy = subprocess.Popen([sys.executable, "-c", BUSY], env={k: v for k, v in os.environ.items()
                                                               if not k.endswith("_NUM_THREADS")})
    try:
        time.sleep(2.0)                                   # the neighbour's BLAS threads are spinning
        wb = min(run(sc, gs).wall_time_s for _ in range(3))
    finally:
        busy.kill()
    print(f"  compiled loop beside a busy process (numpy matmul loop, default BLAS threads): "
          f"wall {wb:.3f} s, real-time factor {args.duration_s / wb:.0f}, slow-down {wb / w:.2f}x "
          f"(issue 12 target <= 2x; "
          f"this process: one BLAS thread, f16_plant.threads)")
    p = nominal()
    tr = trim(p, altitude_m=4572.0, airspeed_mps=152.4)
    prm = p.packed
    _, _, y = evaluate(tr.x, tr.u, prm, np.nan)
    s = SensorSuite(0.005)
    for k in range(10):
        s.update(k * 0.005, y)
    f = FlightControlSystem(gs)
    f.engage(s.sample(), elevator_rad=tr.elevator_rad, throttle=tr.throttle)
    pilot = PilotInput(nz_cmd_g=0.1, throttle=tr.throttle)
    smp = s.sample()
    rk4_us = per_call_us(lambda: rk4_step(tr.x, tr.u, prm, 0.005, np.nan), 20000)
    print(f"per call: RK4 step {rk4_us:.1f} us, "
          f"outputs {per_call_us(lambda: evaluate(tr.x, tr.u, prm, np.nan), 20000):.1f} us, "
          f"sensor update {per_call_us(lambda: s.update(0.0, y), 20000):.1f} us, "
          f"sensor sample {per_call_us(s.sample, 20000):.1f} us, "
          f"FCS frame {per_call_us(lambda: f.step(smp, pilot), 5000):.1f} us (incl. rescheduling at 5 Hz): "
          f"the Python path's parts")


if __name__ == "__main__":
    main()
