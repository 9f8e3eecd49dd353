"""``f16-linearize``: trim, linearise by central differences and print the modes."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from f16_plant.cli.common import add_condition_args, params_from_args, trim_from_args, trim_table
from f16_plant.cli.entry import cli_entry
from f16_plant.linearize import linearize
from f16_plant.modes import lateral_modes, longitudinal_modes
from f16_plant.status import EnvelopeError
from f16_plant.trim import TrimError


def _matrix(name: str, m: np.ndarray, rows, cols) -> str:
    head = f"{name}: rows {list(rows)}, columns {list(cols)}"
    return head + "\n" + np.array2string(np.asarray(m), precision=5, suppress_small=True,
                                         max_line_width=120)


@cli_entry("f16-linearize")
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="f16-linearize",
                                description=__doc__.split(":", 1)[1].strip())
    add_condition_args(p)
    p.add_argument("--matrices", action="store_true",
                   help="also print the longitudinal and lateral A, B, C, D (SI, rad)")
    p.add_argument("--npz", metavar="PATH", help="save the full A, B, C, D and names to .npz")
    args = p.parse_args(argv)
    try:
        params = params_from_args(args)
        tr = trim_from_args(args, params)
        lin = linearize(tr, params)
    except (TrimError, EnvelopeError, ValueError) as e:
        print(f"f16-linearize: error: {e}", file=sys.stderr)
        return 2
    print(trim_table(tr))
    long5, lat = lin.longitudinal(include_altitude=True), lin.lateral()
    print("\nlongitudinal modes (states V m/s, alpha rad, q rad/s, theta rad; actuators held):")
    for mode in longitudinal_modes(lin.longitudinal()).values():
        print("  ", mode)
    ev = np.linalg.eigvals(long5.A)
    print("   with altitude (density gradient):", np.array2string(np.sort_complex(ev), precision=5))
    print("lateral-directional modes (states beta rad, p rad/s, r rad/s, phi rad):")
    for mode in lateral_modes(lat).values():
        print("  ", mode)
    if args.matrices:
        for sys_ in (long5, lat):
            print()
            for name in "ABCD":
                rows = sys_.state_labels if name in "AB" else sys_.output_labels
                cols = sys_.state_labels if name in "AC" else sys_.input_labels
                print(_matrix(f"{sys_.name}.{name}", getattr(sys_, name), rows, cols))
    if args.npz:
        np.savez(args.npz, A=lin.a, B=lin.b, C=lin.c, D=lin.d, states=lin.state_names,
                 inputs=lin.input_names, outputs=lin.output_names)
        print(f"wrote {args.npz}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
