"""f16-sweep: the nonlinear sweep of the flown schedule at the clearance's sampled points (step,
2 g pull, full aft stick, 4 g banked turn at each), against the issue-11 criteria; writes
sweep.csv and sweep.md. Exit 0 when every flight meets every criterion, 1 when one does not,
2 on a usage error."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from f16_plant.cli.common import add_batch_args, check_count
from f16_plant.cli.entry import cli_entry


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="f16-sweep", description=__doc__,
                                epilog="Example: f16-sweep --clearance docs/clearance/clearance.csv "
                                       "--points 30")
    p.add_argument("--clearance", type=Path, default=Path("docs/clearance/clearance.csv"),
                   help="clearance table with the sampled points (f16-clear writes it; default: %(default)s)")
    p.add_argument("--points", type=int, default=30, help="how many of its points (default: %(default)s)")
    p.add_argument("--schedule", type=Path, default=None, help="gain schedule (default: the shipped one)")
    add_batch_args(p, "out/sweep")
    return p


@cli_entry("f16-sweep")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    check_count(parser(), "jobs", args.jobs, 1, 64)
    check_count(parser(), "points", args.points, 1, 10_000)
    from f16_fcs.schedule import ScheduleError, load_schedule

    from f16_sim.sweep import points_from_clearance, run_sweep, write_sweep_report

    try:
        if args.schedule is not None:
            load_schedule(args.schedule)
        points = points_from_clearance(args.clearance, args.points)
        if not points:
            raise ValueError(f"{args.clearance}: no point inside the envelope")
        args.out.mkdir(parents=True, exist_ok=True)
    except (OSError, ValueError, KeyError, ScheduleError) as e:
        print(f"f16-sweep: {e}", file=sys.stderr)
        return 2
    rows = run_sweep(points, str(args.schedule.resolve()) if args.schedule else None, jobs=args.jobs,
                     progress=not args.quiet)
    md = write_sweep_report(rows, args.out)
    ok = sum(not r["failed"] for r in rows)
    print(f"{ok}/{len(rows)} flights meet every criterion ({len(points)} points); report: {md}")
    return 0 if ok == len(rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
