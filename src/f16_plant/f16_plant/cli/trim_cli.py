"""``f16-trim``: trim the F-16 at a flight condition, print the result and optionally save JSON."""

from __future__ import annotations

import argparse
import json
import sys

from f16_plant.cli.common import add_condition_args, params_from_args, trim_from_args, trim_table
from f16_plant.cli.entry import cli_entry
from f16_plant.status import EnvelopeError, describe
from f16_plant.trim import TrimError


@cli_entry("f16-trim")
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="f16-trim", description=__doc__.split(":", 1)[1].strip())
    add_condition_args(p)
    p.add_argument("--json", metavar="PATH", help="write the trim (SI, rad, plus _deg copies) as JSON")
    args = p.parse_args(argv)
    try:
        params = params_from_args(args)
        tr = trim_from_args(args, params)
    except (TrimError, EnvelopeError, ValueError) as e:
        print(f"f16-trim: error: {e}", file=sys.stderr)
        return 2
    print(trim_table(tr))
    for text in describe(tr.flags):
        print(f"note: {text}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(tr.to_dict(), f, indent=2)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
