"""f16-clear: clear the flown (interpolated) gain schedule at seeded random points between the
design nodes: stability, classical margins at every break (exact 80 ms), disk margin,
closed-loop short period and commanded response; writes clearance.md / .csv and maps. Exit 0 when
every point meets every requirement, 1 when one does not, 2 on a usage error."""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

from f16_fcs.schedule import DEFAULT_SCHEDULE, ScheduleError
from f16_plant.cli.common import add_batch_args, check_count
from f16_plant.cli.entry import cli_entry

from f16_design.paths import DEFAULT_DESIGN


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="f16-clear", description=__doc__,
                                epilog="Example: f16-clear --points 300 --jobs 2 --out out/clearance")
    p.add_argument("--schedule", type=Path, default=DEFAULT_SCHEDULE,
                   help="gain schedule to clear (default: the shipped one, %(default)s)")
    p.add_argument("--config", type=Path, default=DEFAULT_DESIGN,
                   help="design settings YAML with the analysis model, requirements and the clearance box "
                        "(default: %(default)s)")
    p.add_argument("--points", type=int, default=None,
                   help="points inside the envelope (default: the config's 'clearance.points')")
    p.add_argument("--seed", type=int, default=None, help="random seed (default: the config's)")
    p.add_argument("--explain", type=float, nargs=4, metavar=("ALTITUDE_M", "MACH", "XCG", "WEIGHT"),
                   help="instead of the sample: at this one point, the requirements the interpolated law "
                        "misses, the same aircraft flown with each corner node's gains alone, and a point "
                        "design of its own (Markdown to stdout)")
    add_batch_args(p, "out/clearance")
    return p


@cli_entry("f16-clear")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    check_count(parser(), "jobs", args.jobs, 1, 64)
    check_count(parser(), "points", args.points, 1, 100_000)
    check_count(parser(), "seed", args.seed, 0, 2 ** 63 - 1)
    from f16_fcs.schedule import load_schedule

    from f16_design.clearance import run_clearance
    from f16_design.clearance_report import write_clearance_report
    from f16_design.config import ConfigError, load_design_config
    from f16_plant import nominal

    try:
        cfg = load_design_config(args.config, actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
        load_schedule(args.schedule)                       # refuse a bad file before any work
        st = cfg.clearance
        if st is None:
            raise ConfigError(f"{args.config}: no 'clearance' block")
        st = dataclasses.replace(st, points=args.points or st.points,
                                 seed=st.seed if args.seed is None else args.seed)
        if args.explain:
            return _explain(args, cfg)
        args.out.mkdir(parents=True, exist_ok=True)
        if not os.access(args.out, os.W_OK):
            raise OSError(f"output directory {args.out} is not writable")
    except (ConfigError, ScheduleError, OSError) as e:
        print(f"f16-clear: {e}", file=sys.stderr)
        return 2
    run = run_clearance(args.schedule.resolve(), cfg, st, jobs=args.jobs, progress=not args.quiet)
    md = write_clearance_report(run, args.out)
    ins = run.inside
    n_pass = sum(p.passed for p in ins)
    print(f"{n_pass}/{len(ins)} points meet every requirement ({len(run.points) - len(ins)} draws outside "
          f"the envelope); {run.wall_time_s:.1f} s; report: {md}")
    return 0 if n_pass == len(ins) else 1


def _explain(args, cfg) -> int:
    import math

    from f16_fcs.schedule import load_schedule

    from f16_design.clearance import explain_point
    from f16_design.grid import GridPoint

    h, mach, xcg, w = args.explain
    if not all(math.isfinite(v) for v in args.explain):
        print(f"f16-clear: --explain needs four finite numbers, got {args.explain}", file=sys.stderr)
        return 2
    try:
        lines = explain_point(load_schedule(args.schedule), cfg, GridPoint(h, mach, xcg, w))
    except ValueError as e:                                   # TrimError, EnvelopeError
        print(f"f16-clear: --explain {h:g} {mach:g} {xcg:g} {w:g}: {str(e).splitlines()[0]}", file=sys.stderr)
        return 2
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
