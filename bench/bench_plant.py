"""Benchmark of the F-16 plant: derivative, RK4 step, real-time factor, trim, linearise, batch.

Run from the repository root::

    .venv/bin/python bench/bench_plant.py [--quick] [--repeats N] [--batch N]

Every figure is timed with ``time.perf_counter_ns`` after a warm-up; the first call of each
compiled kernel (numba compile, or load from its on-disk cache) is reported separately.
Micro-benchmarks time each call alone (so they include the timer overhead, printed below).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from collections.abc import Callable

import numpy as np

T_IMPORT0 = time.perf_counter_ns()
from f16_plant import F16Plant, TrimError, linearize, nominal, plant, trim  # noqa: E402

T_IMPORT_MS = (time.perf_counter_ns() - T_IMPORT0) / 1e6

NAN = float("nan")
REF_ALT_M, REF_V_MPS = 4572.0, 152.4
SIM_S = 60.0
TARGET_STEP_US = 20.0
TARGET_BATCH_SPS = 1.0e5
VERDICT = ("MISSED", "OK")
REFERENCES = (  # (name, µs, what it is compared with)
    ("Rust hi-fi model, RK4 step", 106.0, "step"),
    ("JSBSim C++ F-16, step", 8.4, "step"),
    ("pure-Python Stevens-Lewis, derivative (low)", 60.0, "deriv"),
    ("pure-Python Stevens-Lewis, derivative (high)", 110.0, "deriv"),
)
TRIM_POINTS = ((1500.0, 120.0), (1500.0, 250.0), (3000.0, 150.0), (4572.0, 152.4),
               (6000.0, 180.0), (7500.0, 200.0), (9000.0, 140.0), (9000.0, 230.0),
               (10500.0, 220.0), (12000.0, 250.0))


def stats_ns(samples_ns: list[int] | np.ndarray) -> tuple[float, float]:
    """(median, p90) of a list of durations in ns."""
    a = np.asarray(samples_ns, dtype=float)
    return float(np.median(a)), float(np.percentile(a, 90))


def time_calls(fn: Callable[[], object], n: int) -> np.ndarray:
    """Durations (ns) of n separate calls of fn."""
    out = np.empty(n, dtype=np.int64)
    clock = time.perf_counter_ns
    for i in range(n):
        t0 = clock()
        fn()
        out[i] = clock() - t0
    return out


def first_call_ms(fn: Callable[[], object]) -> tuple[float, object]:
    """(duration in ms, result) of one call."""
    t0 = time.perf_counter_ns()
    out = fn()
    return (time.perf_counter_ns() - t0) / 1e6, out


def warm_up(prm: np.ndarray) -> list[tuple[str, float, str]]:
    """First calls of every kernel on a crude state (before trim has touched them)."""
    x = np.zeros(19)
    x[2], x[3], x[6], x[13] = -REF_ALT_M, REF_V_MPS, 1.0, 20.0
    u = np.array([0.3, 0.0, 0.0, 0.0])
    kernels = (
        ("evaluate", plant.evaluate, lambda: plant.evaluate(x, u, prm, NAN)),
        ("rk4_step", plant.rk4_step, lambda: plant.rk4_step(x, u, prm, 0.01, NAN)),
        ("rk4_batch", plant.rk4_batch, lambda: plant.rk4_batch(x[None], u[None], prm, 0.01, NAN)),
        ("simulate_open_loop", plant.simulate_open_loop,
         lambda: plant.simulate_open_loop(x, u[None], prm, 0.01, NAN)),
    )
    out = []
    for name, disp, call in kernels:  # numba's cache statistics tell a cache load from a compile
        ms = first_call_ms(call)[0]
        out.append((name, ms, "cache-load" if sum(disp.stats.cache_hits.values()) else "compile"))
    return out


def micro(tr, plant_obj: F16Plant, n: int) -> dict[str, tuple[float, float]]:
    """Derivative and RK4 step, kernel and wrapper: name -> (median µs, p90 µs)."""
    x, u, prm = tr.x, tr.u, plant_obj.params.packed
    calls = {
        "derivative  kernel evaluate()": lambda: plant.evaluate(x, u, prm, NAN),
        "derivative  F16Plant.derivative": lambda: plant_obj.derivative(x, u),
        "RK4 step    kernel rk4_step()": lambda: plant.rk4_step(x, u, prm, 0.01, NAN),
        "RK4 step    F16Plant.step": lambda: plant_obj.step(x, u, 0.01),
    }
    res = {}
    for name, fn in calls.items():
        time_calls(fn, min(n, 1000))
        med, p90 = stats_ns(time_calls(fn, n))
        res[name] = (med / 1e3, p90 / 1e3)
    return res


def realtime(tr, plant_obj: F16Plant, reps: int) -> list[tuple[str, float, float, float]]:
    """60 s flights: (name, median RTF, p90-slow RTF, µs per step)."""
    n = round(SIM_S / 0.01)
    us10, us1 = np.tile(tr.u, (n, 1)), np.tile(tr.u, (10 * n, 1))
    runs = [(f"simulate() dt=10 ms, {n} steps", n, lambda: plant_obj.simulate(tr.x, us10, 0.01)),
            (f"simulate() dt=1 ms, {10 * n} steps", 10 * n, lambda: plant_obj.simulate(tr.x, us1, 0.001)),
            (f"Python loop of F16Plant.step, {n} x 10 ms", n, lambda: python_loop(tr, plant_obj, n))]
    rows = []
    for name, n_steps, fn in runs:
        med, p90 = stats_ns(time_calls(fn, reps))
        rows.append((name, SIM_S * 1e9 / med, SIM_S * 1e9 / p90, med / n_steps / 1e3))
    return rows


def python_loop(tr, plant_obj: F16Plant, n: int) -> np.ndarray:
    """n steps of F16Plant.step from the trim, one Python call per step."""
    x = tr.x
    for _ in range(n):
        x, _flags = plant_obj.step(x, tr.u, 0.01)
    return x


def trim_and_linearise(params, points) -> tuple[list[float], list[float], list[str]]:
    """Trim (and linearise) each point: (trim ms list, linearise ms list, skipped labels)."""
    t_trim, t_lin, skipped = [], [], []
    for alt, v in points:
        t0 = time.perf_counter_ns()
        try:
            tr = trim(params, altitude_m=alt, airspeed_mps=v)
        except TrimError:
            skipped.append(f"h={alt:g} m V={v:g} m/s")
            continue
        t_trim.append((time.perf_counter_ns() - t0) / 1e6)
        t0 = time.perf_counter_ns()
        linearize(tr, params)
        t_lin.append((time.perf_counter_ns() - t0) / 1e6)
    return t_trim, t_lin, skipped


def batch(tr, plant_obj: F16Plant, n_air: int, reps: int) -> tuple[float, float, int]:
    """step_batch of n_air slightly different aircraft: (median s, p90 s, rows with flags)."""
    rng = np.random.default_rng(0)
    xs = np.tile(tr.x, (n_air, 1))
    xs[:, [3, 5]] *= 1.0 + rng.uniform(-0.005, 0.005, size=(n_air, 2))  # u, w by < 1 %
    us = np.tile(tr.u, (n_air, 1))
    _, flags = plant_obj.step_batch(xs, us, 0.01)
    med, p90 = stats_ns(time_calls(lambda: plant_obj.step_batch(xs, us, 0.01), reps))
    return med / 1e9, p90 / 1e9, int(np.count_nonzero(flags))


def print_header(overhead_ns: float, first: list[tuple[str, float, str]], args, tr) -> None:
    print("F-16 plant benchmark")
    print(f"  python {platform.python_version()}, numpy {np.__version__}, "
          f"{os.cpu_count()} CPUs, {platform.machine()}; repeats={args.repeats}, batch={args.batch}")
    print(f"  timer overhead (empty timed call): {overhead_ns:.0f} ns (included in micro figures)")
    print(f"\nFirst calls (import of f16_plant: {T_IMPORT_MS:.0f} ms)")
    for name, ms, kind in first:
        print(f"  {name:<22s} {ms:9.1f} ms  ({kind})")
    print(f"\nreference trim (engine flies): h={REF_ALT_M:g} m, V={REF_V_MPS:g} m/s, alpha="
          f"{math.degrees(tr.alpha_rad):.2f} deg, throttle={tr.throttle:.3f}, mach={tr.mach:.3f}")


def print_micro(res: dict[str, tuple[float, float]]) -> None:
    print(f"\n{'benchmark':<38s}{'median':>10s}{'p90':>10s}  unit  target")
    for name, (med, p90) in res.items():
        tgt = f"<= {TARGET_STEP_US:g} µs {VERDICT[med <= TARGET_STEP_US]}" if "RK4" in name else ""
        print(f"{name:<38s}{med:10.2f}{p90:10.2f}  µs    {tgt}")


def print_realtime(rows: list[tuple[str, float, float, float]]) -> None:
    print(f"\n{'60 s open-loop flight':<42s}{'RTF med':>10s}{'RTF p90':>10s}{'µs/step':>10s}")
    for name, rtf, rtf_slow, us_step in rows:
        print(f"{name:<42s}{rtf:10.0f}{rtf_slow:10.0f}{us_step:10.2f}")
    print("  (RTF = simulated s / wall s; 'RTF p90' is the slow tail; simulate() also computes outputs)")


def print_trim(t_trim: list[float], t_lin: list[float], skipped: list[str], n_pts: int) -> None:
    print(f"\n{'trim / linearise':<38s}{'median':>10s}{'p90':>10s}  unit")
    for name, ts in (("trim() per point", t_trim), ("linearize() per point", t_lin)):
        if ts:
            print(f"{name:<38s}{np.median(ts):10.1f}{np.percentile(ts, 90):10.1f}  ms")
    print(f"  {len(t_trim)} of {n_pts} conditions trimmed, {len(skipped)} skipped (TrimError)"
          + (": " + "; ".join(skipped) if skipped else ""))


def print_batch(med_s: float, p90_s: float, n_air: int, n_flag: int) -> None:
    sps, sps_slow = n_air / med_s, n_air / p90_s
    print(f"\nbatch: F16Plant.step_batch, N={n_air}, dt=10 ms ({n_flag} rows with status flags)")
    print(f"  {med_s * 1e3:.2f} ms per call (p90 {p90_s * 1e3:.2f} ms) = {med_s / n_air * 1e6:.2f} "
          f"µs per aircraft-step")
    print(f"  {sps:.3g} aircraft-steps/s (p90 {sps_slow:.3g})   target >= {TARGET_BATCH_SPS:.0e} "
          f"{VERDICT[sps >= TARGET_BATCH_SPS]}")


def print_references(res: dict[str, tuple[float, float]]) -> None:
    ours = {"step": res["RK4 step    kernel rk4_step()"][0],
            "deriv": res["derivative  kernel evaluate()"][0]}
    print("\nreferences (ratio = ours / reference; < 1 means we are faster)")
    for name, ref_us, kind in REFERENCES:
        label = "kernel RK4 step" if kind == "step" else "kernel derivative"
        r = ours[kind] / ref_us
        speed = f"{1 / r:.1f}x faster" if r < 1 else f"{r:.1f}x slower"
        print(f"  {name:<46s}{ref_us:7.1f} µs  ours ({label}) {ours[kind]:6.2f} µs  "
              f"ratio {r:5.3f} ({speed})")


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=None, help="timed calls per micro-benchmark "
                    "(default 20000, 2000 with --quick); flights and batch scale down from it")
    ap.add_argument("--batch", type=int, default=1000, help="aircraft in the batch step (default 1000)")
    ap.add_argument("--quick", action="store_true",
                    help="fewer repeats and 4 trim points (a smoke run of a few seconds)")
    args = ap.parse_args()
    if args.repeats is None:
        args.repeats = 2000 if args.quick else 20000
    if args.repeats < 1 or args.batch < 1:
        ap.error("--repeats and --batch must be >= 1")
    return args


def main() -> None:
    args = parse_args()
    params = nominal()
    plant_obj = F16Plant(params)
    first = warm_up(params.packed)
    ms, tr = first_call_ms(lambda: trim(params, altitude_m=REF_ALT_M, airspeed_mps=REF_V_MPS))
    first.append(("trim (reference point)", ms, "Python + scipy"))
    first.append(("linearize", first_call_ms(lambda: linearize(tr, params))[0], "first call"))
    overhead = stats_ns(time_calls(lambda: None, 20000))[0]
    print_header(overhead, first, args, tr)
    res = micro(tr, plant_obj, args.repeats)
    print_micro(res)
    macro_reps = 2 if args.quick else max(3, min(10, args.repeats // 2000))
    print_realtime(realtime(tr, plant_obj, macro_reps))
    points = TRIM_POINTS[::3] if args.quick else TRIM_POINTS
    print_trim(*trim_and_linearise(params, points), len(points))
    batch_reps = 5 if args.quick else max(10, min(100, args.repeats // 200))
    med_s, p90_s, n_flag = batch(tr, plant_obj, args.batch, batch_reps)
    print_batch(med_s, p90_s, args.batch, n_flag)
    print_references(res)


if __name__ == "__main__":
    main()
