"""``f16-open-loop``: the main job until the node graph exists: trim, fly 60 s open loop with an
elevator doublet, print a summary and write a time-history plot (PNG)."""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

from f16_plant.cli.common import add_condition_args, params_from_args, trim_from_args, trim_table
from f16_plant.cli.entry import cli_entry
from f16_plant.input_models import MAX_FLIGHT_S
from f16_plant.plant import F16Plant, TimeHistory
from f16_plant.state import U_DE
from f16_plant.status import EnvelopeError, describe
from f16_plant.trim import TrimError


def doublet_commands(u_trim: np.ndarray, n_steps: int, dt_s: float, *, start_s: float,
                     width_s: float, amplitude_rad: float) -> np.ndarray:
    """Commands (n, 4): trim, with +amplitude on the elevator for ``width_s`` from ``start_s``
    and -amplitude for the next ``width_s``."""
    t = np.arange(n_steps) * dt_s
    us = np.tile(u_trim, (n_steps, 1))
    us[(t >= start_s) & (t < start_s + width_s), U_DE] += amplitude_rad
    us[(t >= start_s + width_s) & (t < start_s + 2 * width_s), U_DE] -= amplitude_rad
    return us


def plot(th: TimeHistory, path: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = np.degrees
    panels = [("elevator (deg)", [("command", d(th.u[:, U_DE])),
                                  ("position", d(th.state("elevator_rad")))]),
              ("alpha, theta (deg)", [("alpha", d(th.output("alpha_rad"))),
                                      ("theta", d(th.output("theta_rad")))]),
              ("pitch rate (deg/s)", [("q", d(th.output("q_rps")))]),
              ("Nz at accelerometer (g)", [("nz", th.output("nz_g"))]),
              ("true airspeed (m/s)", [("V", th.output("vt_mps"))]),
              ("altitude (m)", [("h", th.output("alt_m"))])]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(9, 11))
    for ax, (label, lines) in zip(axes, panels):
        for name, values in lines:
            ax.plot(th.t_s, values, label=name, lw=1.2)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.4)
        if len(lines) > 1:
            ax.legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


@cli_entry("f16-open-loop")
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="f16-open-loop", description=__doc__.split(":", 1)[1].strip())
    add_condition_args(p)
    p.add_argument("--duration-s", type=float, default=60.0,
                   help=f"flight time, s (up to {MAX_FLIGHT_S:g}; default 60)")
    p.add_argument("--dt-s", type=float, default=0.01, help="RK4 step, s (1e-3..2e-2, default 0.01)")
    p.add_argument("--doublet-deg", type=float, default=1.0,
                   help="elevator doublet amplitude, deg (default 1; 0 = none)")
    p.add_argument("--doublet-start-s", type=float, default=2.0, help="doublet start, s")
    p.add_argument("--doublet-width-s", type=float, default=1.0, help="each half of the doublet, s")
    p.add_argument("--out", default="out", help="output directory for the PNG (default out/)")
    args = p.parse_args(argv)
    try:
        params = params_from_args(args)
        tr = trim_from_args(args, params)
        if not 0 < args.duration_s <= MAX_FLIGHT_S:
            raise ValueError(f"--duration-s={args.duration_s} must be in (0, {MAX_FLIGHT_S:g}] s")
        if not 1e-3 <= args.dt_s <= 2e-2:
            raise ValueError(f"--dt-s={args.dt_s} must be in [0.001, 0.02] s (RK4 stability and memory)")
        for name in ("doublet_deg", "doublet_start_s", "doublet_width_s"):
            if not math.isfinite(getattr(args, name)):
                raise ValueError(f"--{name.replace('_', '-')}={getattr(args, name)} must be finite")
        if not abs(args.doublet_deg) <= 25.0 or args.doublet_width_s <= 0:
            raise ValueError(f"the doublet needs |--doublet-deg| <= 25 (the elevator's travel) and "
                             f"--doublet-width-s > 0, got {args.doublet_deg}, {args.doublet_width_s}")
        n = int(round(args.duration_s / args.dt_s))
        us = doublet_commands(tr.u, n, args.dt_s, start_s=args.doublet_start_s,
                              width_s=args.doublet_width_s,
                              amplitude_rad=math.radians(args.doublet_deg))
        plant = F16Plant(params)
        t0 = time.perf_counter()
        th = plant.simulate(tr.x, us, args.dt_s, thrust_n=tr.thrust_override_n)
        wall = time.perf_counter() - t0
    except (TrimError, EnvelopeError, ValueError) as e:
        print(f"f16-open-loop: error: {e}", file=sys.stderr)
        return 2
    print("trim:\n" + trim_table(tr))
    d = math.degrees
    y = th.output
    print(f"\nopen-loop flight: {args.duration_s:.1f} s at dt = {args.dt_s * 1e3:.1f} ms, "
          f"elevator doublet +-{args.doublet_deg:.2f} deg from t = {args.doublet_start_s:.1f} s")
    print(f"{'signal':24s} {'min':>10s} {'max':>10s} {'final':>10s}")
    for name, values, unit in (("alpha (deg)", d(1) * y("alpha_rad"), ""),
                               ("pitch rate (deg/s)", d(1) * y("q_rps"), ""),
                               ("Nz (g)", y("nz_g"), ""), ("airspeed (m/s)", y("vt_mps"), ""),
                               ("altitude (m)", y("alt_m"), ""),
                               ("bank (deg)", d(1) * y("phi_rad"), "")):
        print(f"{name:24s} {values.min():10.3f} {values.max():10.3f} {values[-1]:10.3f}{unit}")
    print(f"wall time {wall * 1e3:.1f} ms, real-time factor {args.duration_s / wall:.0f}x")
    for text in describe(th.flags):
        print(f"note: {text}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    png = out / "open_loop.png"
    plot(th, png, f"F-16 open loop from {tr.kind} trim: h = {tr.altitude_m:.0f} m, "
                  f"V = {tr.airspeed_mps:.1f} m/s, xcg = {params.xcg:.2f}, "
                  f"doublet {args.doublet_deg:.1f} deg")
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
