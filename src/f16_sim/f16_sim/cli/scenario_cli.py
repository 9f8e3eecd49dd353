"""f16-scenario: fly scenarios offline (plant + sensors + flight control), write time histories
(NPZ), plots (PNG) and a metrics table (Markdown and JSON)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from f16_plant.cli.entry import cli_entry


def parser() -> argparse.ArgumentParser:
    from f16_sim.scenario import shipped
    p = argparse.ArgumentParser(prog="f16-scenario", description=__doc__,
                                epilog=f"Shipped scenarios: {', '.join(shipped())}")
    p.add_argument("scenarios", nargs="*",
                   help="scenario names (shipped) or YAML paths (default: all shipped)")
    p.add_argument("--all", action="store_true",
                   help="fly every shipped scenario (the default when no name is given)")
    p.add_argument("--out", type=Path, default=Path("out/scenarios"),
                   help="output directory (default: %(default)s)")
    p.add_argument("--schedule", type=Path, default=None,
                   help="gain schedule YAML (default: the shipped one)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


@cli_entry("f16-scenario")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    import numpy as np
    from f16_fcs.schedule import DEFAULT_SCHEDULE, ScheduleError, load_schedule
    from tqdm import tqdm

    from f16_plant import nominal
    from f16_sim.metrics import run_metrics
    from f16_sim.plots import plot_run
    from f16_sim.runner import run
    from f16_sim.scenario import ScenarioError, load_scenario, shipped

    names = shipped() if (args.all or not args.scenarios) else args.scenarios
    try:
        scenarios = [load_scenario(n) for n in names]
        schedule = load_schedule(args.schedule or DEFAULT_SCHEDULE)
    except (ScenarioError, ScheduleError) as e:
        print(f"f16-scenario: {e}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    rate = nominal().elevator.rate_rad_s
    table = {}
    for sc in tqdm(scenarios, desc="scenarios", unit="run", disable=args.quiet):
        r = run(sc, schedule)
        np.savez_compressed(args.out / f"{sc.name}.npz", **r.signals)
        if not args.no_plots:
            plot_run(r, args.out / f"{sc.name}.png")
        table[sc.name] = run_metrics(r, rate)
    (args.out / "metrics.json").write_text(json.dumps(table, indent=1, default=float))
    cols = ["nz_min_g", "nz_max_g", "alpha_max_deg", "vt_min_mps", "vt_max_mps",
            "elevator_rate_limited_longest_s", "nz_oscillation_growth", "failsafe_frames", "real_time_factor"]
    lines = ["| scenario | " + " | ".join(cols) + " | step metrics | aborted |",
             "|" + "---|" * (len(cols) + 3)]
    for name, m in table.items():
        steps = "; ".join(f"{k.split('_', 1)[1]} {v:.3g}" for k, v in m.items() if k.startswith("step@"))
        vals = " | ".join(f"{m.get(c, math.nan):.3g}" for c in cols)
        lines.append(f"| {name} | {vals} | {steps} | {m.get('aborted') or ''} |")
    (args.out / "metrics.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    png = "no PNG" if args.no_plots else "PNG"
    print(f"wrote {len(table)} runs to {args.out}/ (NPZ, {png}, metrics.md, metrics.json)")
    return 0 if all(not m.get("aborted") for m in table.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
