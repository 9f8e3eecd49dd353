"""Benchmark of the ROS 2 SIL graph (issue 6): lockstep real-time factor of the multi-process
graph (with and without the recorder) and of the in-process graph, the CPU each process spends
per frame; in real-time mode the control-period jitter and the frame-tick-to-command latency
(median, p99), the failsafe frames and dropped commands, and the Nz difference to the lockstep
flight, with the real-time CPU placement and without it; every graph as a ratio to the offline
runner measured in the same run. Prints figures, asserts
nothing.  Run: .venv/bin/python bench/bench_ros_graph.py [--scenario NAME] [--repeat N]"""

from __future__ import annotations

import argparse
import json
import os
import random
import tempfile
import time
from pathlib import Path

import numpy as np
from f16_bringup.bag import flight_signals, read_bag
from f16_bringup.graph import InProcessGraph
from f16_bringup.launcher import SilLaunch, fly
from f16_plant.threads import limit_math_threads
from f16_sim.scenario import load_scenario


def _cpu_s(pid: int) -> float:
    """User + system CPU time (s) of a process, from /proc (Linux)."""
    f = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")


def multi(scenario: str, mode: str, record: bool, pin: bool = True) -> dict:
    """One flight through the launcher; also the CPU each node used between the flight's first
    sim second and its end (s)."""
    first, last = {}, {}

    def hook(lc, mon):
        for n, p in lc.procs.items():
            try:
                last[n] = _cpu_s(p.pid)
            except OSError:
                pass
        if mon.t_s >= 0 and not first:
            first.update(last)

    with tempfile.TemporaryDirectory() as d:
        lc = SilLaunch(scenario, Path(d) / "sil", domain_id=random.randint(1, 101), mode=mode, record=record,
                       pin=pin)
        res = fly(lc, progress=False, hook=hook)
        if res["error"]:
            raise RuntimeError(res["error"])
        timing = json.loads((lc.out / "counts" / "plant_timing.json").read_text())
        sig = flight_signals(read_bag(lc.bag)) if record else {}
    cpu = {n: last[n] - first.get(n, 0.0) for n in last}
    return {"wall_s": res["wall_s"], "cpu_s": cpu, "sig": sig} | timing


def inprocess(scenario: str, record: bool) -> float:
    with tempfile.TemporaryDirectory() as d:
        with InProcessGraph(
            scenario, random.randint(1, 101), bag_dir=Path(d) / "bag" if record else None
        ) as g:
            return g.run()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenario", default="sil_default")
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    limit_math_threads()
    T = load_scenario(a.scenario).duration_s
    rows = []
    cpu_rows = []
    for rec in (True, False):
        runs = [multi(a.scenario, "lockstep", rec) for _ in range(a.repeat)]
        w = [r_["wall_s"] for r_ in runs]
        if rec:
            cpu_rows, lock_sig = runs[-1]["cpu_s"], runs[-1]["sig"]
        rows.append(
            (f"multi-process lockstep, recorder {'on' if rec else 'off'}", T / np.median(w), T / max(w))
        )
        w = [inprocess(a.scenario, rec) for _ in range(a.repeat)]
        rows.append((f"in-process lockstep, recorder {'on' if rec else 'off'}", T / np.median(w), T / max(w)))
    print(f"{a.scenario}: {T:.0f} s of flight, 100 Hz control, 200 Hz plant, {a.repeat} runs each")
    print("| graph | real-time factor (median) | worst |\n|---|---|---|")
    for name, m, worst in rows:
        print(f"| {name} | {m:.2f} | {worst:.2f} |")
    frames = T / 0.01
    print("\nCPU per 10 ms frame, lockstep with the recorder (last run; user + system, /proc):")
    print("| process | CPU per frame (ms) |\n|---|---|")
    for n, c in sorted(cpu_rows.items(), key=lambda kv: -kv[1]):
        print(f"| {n} | {1e3 * c / frames:.2f} |")
    print(f"| all | {1e3 * sum(cpu_rows.values()) / frames:.2f} |")
    from f16_bringup.bringup import realtime_cpus
    from f16_sim.runner import run

    offline = {}
    run(load_scenario(a.scenario))                    # warm: numba's cache, the schedule
    for compiled in (True, False):
        w = []
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            run(load_scenario(a.scenario), compiled=compiled)
            w.append(time.perf_counter() - t0)
        offline[compiled] = T / np.median(w)
    print(f"\noffline runner, same run: {offline[True]:.0f}x real time compiled, "
          f"{offline[False]:.0f}x Python")
    print("| graph | real-time factor | ratio to the offline runner (compiled / Python) |\n|---|---|---|")
    for name, m, _ in rows:
        print(f"| {name} | {m:.2f} | {m / offline[True]:.4f} / {m / offline[False]:.3f} |")
    can_pin = bool(realtime_cpus(("plant",)))         # one CPU: nothing is pinned anyway
    print("\nreal-time mode, multi-process with recorder (wall clock), pinned (the default: plant + recorder "
          "on one CPU, the loop's nodes on the others) and unpinned, alternating:")
    print("| run | frame period median / p99 / max (ms) | tick -> command median / p99 / max (ms) | failsafe "
          "frames | applied / dropped | max abs(Nz - lockstep Nz) (g) |\n|---|---|---|---|---|---|")
    p99 = {"pinned": [], "unpinned": []}
    for k in range(a.repeat):
        for label, pin in (("pinned", True), ("unpinned", False)):
            if label == "unpinned" and not can_pin:
                continue
            rt = multi(a.scenario, "realtime", True, pin)
            n = min(len(rt["sig"]["t_s"]), len(lock_sig["t_s"]))
            p99[label].append((rt["frame_interval_p99_s"], rt["command_latency_p99_s"]))
            print(f"| {label} {k + 1} | {1e3 * rt['frame_interval_median_s']:.2f} / "
                  f"{1e3 * rt['frame_interval_p99_s']:.2f} / {1e3 * rt['frame_interval_max_s']:.1f} | "
                  f"{1e3 * rt['command_latency_median_s']:.2f} / {1e3 * rt['command_latency_p99_s']:.2f} / "
                  f"{1e3 * rt['command_latency_max_s']:.1f} | {int(np.nansum(rt['sig']['failsafe']))} | "
                  f"{rt['applied_commands']} / {rt['dropped_commands']} | "
                  f"{np.max(np.abs(rt['sig']['nz_g'][:n] - lock_sig['nz_g'][:n])):.4f} |")
    for label, v in p99.items():
        if v:
            per, lat = np.median(np.array(v), axis=0)
            print(f"{label}: median over runs of the p99s: period {1e3 * per:.2f} ms (target 12), tick -> "
                  f"command {1e3 * lat:.2f} ms (target 5)")

if __name__ == "__main__":
    main()
