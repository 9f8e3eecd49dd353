"""f16-design: design the longitudinal EMF gain schedule over the envelope, write the YAML and
the report."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from f16_fcs.schedule import DEFAULT_SCHEDULE
from f16_plant.cli.entry import cli_entry

from f16_design.paths import DEFAULT_DESIGN, DEFAULT_GRID


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="f16-design", description=__doc__,
        epilog="Example: f16-design --jobs 2   (regenerates the shipped schedule and out/design/report.md). "
               "Exit 0 with a schedule written; 1 when the designs cannot fill the grid (one line naming "
               "the node; nothing written); 2 on a usage or input error.")
    p.add_argument("--grid", type=Path, default=DEFAULT_GRID, help="design grid YAML (default: %(default)s)")
    p.add_argument("--config", type=Path, default=DEFAULT_DESIGN,
                   help="design settings YAML: synthesis, analysis, requirements, tuning "
                        "(default: %(default)s)")
    p.add_argument("--schedule", type=Path, default=DEFAULT_SCHEDULE,
                   help="gain schedule YAML to write (default: the one f16_fcs ships, %(default)s)")
    p.add_argument("--report-dir", type=Path, default=Path("out/design"),
                   help="directory of report.md and its PNG figures (default: %(default)s)")
    p.add_argument("--no-report", action="store_true", help="write the schedule only")
    p.add_argument("--jobs", "-j", type=int, default=min(2, os.cpu_count() or 1),
                   help="parallel worker processes for the grid points (default: %(default)s)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    return p


@cli_entry("f16-design")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if args.jobs < 1:
        parser().error("--jobs must be at least 1")
    from f16_design.config import ConfigError
    from f16_design.run import run_design  # heavy imports after --help
    from f16_design.schedule_build import ScheduleBuildError

    try:
        run = run_design(args.grid, args.config, jobs=args.jobs, progress=not args.quiet)
    except (ConfigError, FileNotFoundError) as e:
        print(f"f16-design: {e}", file=sys.stderr)
        return 2
    except ScheduleBuildError as e:      # the settings design too few nodes: no schedule is written
        print(f"f16-design: no schedule written: {e}", file=sys.stderr)
        return 1
    args.schedule.parent.mkdir(parents=True, exist_ok=True)
    run.schedule.save(args.schedule)
    n_pass = sum(d.passed for d in run.designs)
    print(f"designed {len(run.designs)} points ({n_pass} meet every requirement), skipped "
          f"{len(run.skipped)}; cell centres {sum(c.passed for c in run.cells)}/"
          f"{sum(not c.outside for c in run.cells)} pass; "
          f"design {run.design_time_s:.1f} s, total {run.wall_time_s:.1f} s")
    print(f"schedule: {args.schedule}")
    if not args.no_report:
        from f16_design.report import write_report

        print(f"report:   {write_report(run, args.report_dir, args.schedule)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
