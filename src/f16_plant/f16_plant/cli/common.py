"""Shared command-line options: the flight condition and the aircraft loading (SI units)."""

from __future__ import annotations

import argparse
import math

from f16_plant.params import AircraftParams, nominal
from f16_plant.trim import TrimResult, trim

DEFAULT_ALTITUDE_M = 4572.0  # 15 000 ft, the Russell 2003 validation point
DEFAULT_AIRSPEED_MPS = 152.4  # 500 ft/s


def add_condition_args(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("flight condition (SI units; angles in deg on the command line)")
    g.add_argument("--altitude-m", type=float, default=DEFAULT_ALTITUDE_M,
                   help="altitude above sea level, m (default %(default)s = 15 000 ft)")
    g.add_argument("--airspeed-mps", type=float, default=DEFAULT_AIRSPEED_MPS,
                   help="true airspeed, m/s (default %(default)s = 500 ft/s)")
    g.add_argument("--gamma-deg", type=float, default=0.0, help="flight-path angle, deg")
    m = g.add_mutually_exclusive_group()
    m.add_argument("--turn-rate-deg-s", type=float, help="coordinated level turn: turn rate, deg/s")
    m.add_argument("--bank-deg", type=float, help="coordinated level turn: bank angle, deg")
    m.add_argument("--nz-g", type=float, help="wings-level pull-up: normal load factor, g")
    g.add_argument("--no-engine", action="store_true",
                   help="bypass the engine: trim for a thrust (N) instead of a throttle")
    a = p.add_argument_group("aircraft loading")
    a.add_argument("--weight-factor", type=float, default=1.0,
                   help="mass and inertias relative to the nominal 20 500 lb (default 1.0)")
    a.add_argument("--xcg", type=float, default=None,
                   help="CG position, fraction of the mean aerodynamic chord (default 0.30)")


def params_from_args(args: argparse.Namespace) -> AircraftParams:
    params = nominal().with_weight_factor(args.weight_factor)
    return params.with_xcg(args.xcg) if args.xcg is not None else params


def trim_from_args(args: argparse.Namespace, params: AircraftParams) -> TrimResult:
    rad = math.radians
    return trim(params, altitude_m=args.altitude_m, airspeed_mps=args.airspeed_mps,
                gamma_rad=rad(args.gamma_deg),
                turn_rate_rps=None if args.turn_rate_deg_s is None else rad(args.turn_rate_deg_s),
                bank_rad=None if args.bank_deg is None else rad(args.bank_deg),
                nz_g=args.nz_g, engine=not args.no_engine)


def trim_table(tr: TrimResult) -> str:
    d = math.degrees
    rows = [("kind", tr.kind, ""), ("altitude", f"{tr.altitude_m:.1f}", "m"),
            ("true airspeed", f"{tr.airspeed_mps:.3f}", "m/s"), ("Mach", f"{tr.mach:.4f}", "-"),
            ("dynamic pressure", f"{tr.qbar_pa:.1f}", "Pa"),
            ("flight-path angle", f"{d(tr.gamma_rad):.3f}", "deg"),
            ("angle of attack", f"{d(tr.alpha_rad):.5f}", "deg"),
            ("sideslip", f"{d(tr.beta_rad):.5f}", "deg"), ("bank", f"{d(tr.phi_rad):.4f}", "deg"),
            ("pitch attitude", f"{d(tr.theta_rad):.5f}", "deg"),
            ("turn rate", f"{d(tr.turn_rate_rps):.4f}", "deg/s"),
            ("pitch rate", f"{d(tr.q_rps):.4f}", "deg/s"),
            ("throttle", f"{tr.throttle:.5f}" if tr.engine else "bypassed", "0..1"),
            ("engine power", f"{tr.power_pct:.3f}" if tr.engine else "bypassed", "%"),
            ("thrust", f"{tr.thrust_n:.1f}", "N"),
            ("elevator", f"{d(tr.elevator_rad):.5f}", "deg"),
            ("aileron", f"{d(tr.aileron_rad):.5f}", "deg"),
            ("rudder", f"{d(tr.rudder_rad):.5f}", "deg"),
            ("leading-edge flap", f"{d(tr.lef_rad):.4f}", "deg"),
            ("Nz at accelerometer", f"{tr.nz_g:.5f}", "g"),
            ("residual norm", f"{tr.residual_norm:.2e}", "-")]
    return "\n".join(f"{name:22s} {value:>14s} {unit}" for name, value, unit in rows)


def add_batch_args(p: argparse.ArgumentParser, out_default: str) -> None:
    """--jobs / --out / --quiet of the batch commands (f16-clear, f16-sweep)."""
    import os
    from pathlib import Path

    p.add_argument("--jobs", "-j", type=int, default=min(2, os.cpu_count() or 1),
                   help="worker processes (default: %(default)s)")
    p.add_argument("--out", type=Path, default=Path(out_default),
                   help="report directory (default: %(default)s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def check_count(p: argparse.ArgumentParser, name: str, value: int | None, lo: int, hi: int) -> None:
    """Exit 2 with one line naming ``--name`` when ``value`` (if given) is outside lo..hi."""
    if value is not None and not lo <= value <= hi:
        p.error(f"--{name} must be in {lo}..{hi}, got {value}")
