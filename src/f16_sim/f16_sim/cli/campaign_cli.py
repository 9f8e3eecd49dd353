"""f16-campaign: a clearance / Monte Carlo campaign (issue 14) on Dask: every run of the campaign
file (scenarios x dispersed flight conditions and model terms) as a task, rows streamed to
Parquet (out/runs/), the worst-case search, and a self-contained HTML report with PNGs.
Re-running on the same --out resumes where it stopped (finished rows are not flown again).
Exit 0 when every run inside the envelope meets every criterion, 1 when one does not, 2 on a
usage error."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from f16_plant.cli.entry import cli_entry


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="f16-campaign", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="Example: f16-campaign default --out out/campaign/default\n"
                                       "         f16-campaign my.yaml --scheduler tcp://127.0.0.1:8786")
    p.add_argument("campaign", nargs="?", default="default",
                   help="shipped campaign name or campaign YAML file (default: %(default)s)")
    p.add_argument("--out", type=Path, default=None, help="output directory (default: out/campaign/<name>)")
    p.add_argument("--scheduler", default=None,
                   help="address of a running Dask scheduler (default: a LocalCluster on this machine)")
    p.add_argument("--workers", type=int, default=None,
                   help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--samples", type=int, default=None, help="override the campaign's number of draws")
    p.add_argument("--fresh", action="store_true", help="discard the rows of an earlier run in --out")
    p.add_argument("--no-search", action="store_true", help="skip the worst-case search")
    p.add_argument("--no-report", action="store_true", help="skip the HTML report")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


@cli_entry("f16-campaign")
def main(argv: list[str] | None = None) -> int:
    import dataclasses

    args = parser().parse_args(argv)
    from f16_plant.loading import InputError

    from f16_sim.campaign import load_campaign

    try:
        c = load_campaign(args.campaign)
        if args.samples is not None:
            if not 1 <= args.samples <= 1_000_000:
                raise InputError(f"--samples must be 1..1000000, got {args.samples}")
            c = dataclasses.replace(c, samples=args.samples)
        if args.workers is not None and not 1 <= args.workers <= 256:
            raise InputError(f"--workers must be 1..256, got {args.workers}")
        if args.scheduler is not None and "://" not in args.scheduler:
            raise InputError(f"--scheduler must be an address like tcp://HOST:PORT, got {args.scheduler!r}")
    except (InputError, OSError) as e:
        print(f"f16-campaign: {e}", file=sys.stderr)
        return 2
    return fly(c, args.out or Path("out/campaign") / c.name, args)


def fly(c, out: Path, args) -> int:
    import contextlib
    import shutil
    import time

    from dask.distributed import Client

    from f16_sim.campaign import LINEAR, RunTable, local_cluster, run_campaign, run_worst_cases
    from f16_sim.campaign_report import summary, write_report

    t0 = time.perf_counter()
    with contextlib.ExitStack() as stack:
        if args.scheduler:
            try:
                client = stack.enter_context(Client(args.scheduler, timeout="20s"))
                client.wait_for_workers(1, timeout=60)
            except OSError as e:                       # TimeoutError included: no scheduler, no worker
                print(f"f16-campaign: no Dask scheduler with a worker at {args.scheduler}: {e}",
                      file=sys.stderr)
                return 2
        else:
            cluster = stack.enter_context(local_cluster(args.workers))
            client = stack.enter_context(Client(cluster))
        if args.fresh and (out / "runs").exists():       # only once there is a cluster to fly on
            shutil.rmtree(out / "runs")
        out.mkdir(parents=True, exist_ok=True)
        n = len(client.scheduler_info(n_workers=-1)["workers"])
        n_all = c.samples * len(c.scenarios)
        n_lin = c.samples if LINEAR in c.scenarios else 0
        print(f"f16-campaign: {c.name}: {n_all} runs ({n_all - n_lin} flights, {n_lin} linear evaluations) "
              f"on {n} Dask workers; "
              f"output {out}/")
        counts = run_campaign(c, out, client, progress=not args.quiet)
        t_runs = time.perf_counter() - t0
        wcs = [] if args.no_search else run_worst_cases(c, client, out)
    table = RunTable(out, c).read()
    s = summary(table)
    print(f"f16-campaign: {counts['flown']} runs done, {counts['resumed']} resumed, in {t_runs:.1f} s wall; "
          f"{s['inside']} inside the envelope, {s['passed']} meet every criterion")
    for k, v in s["criteria"].items():
        if v["applies"]:
            w = v["worst"]
            worst = "worst deficit" if v["what"].startswith("deficit") else "worst"   # linear: limit - value
            print(f"  {k:18s} {v['pass']:5d}/{v['applies']:<5d} pass; {worst} {w['value']:.4g} {v['unit']} "
                  f"(run {w['run_id']}, {w['scenario']})")
    for wc in wcs:
        print(f"  worst-case search: {wc['criterion']} - limit = {wc['violation']:+.4g} after "
              f"{wc['evaluations']} evaluations; scenario {wc['scenario']}")
    if not args.no_report:
        print(f"f16-campaign: report {write_report(c, table, out, wcs)}")
    return 0 if s["passed"] == s["inside"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
