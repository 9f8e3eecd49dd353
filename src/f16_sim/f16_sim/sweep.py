"""Nonlinear sweep of the flown schedule (issue 11, item 7): four manoeuvres at each of the
clearance's sampled points (``f16-clear`` writes them, one row per draw, in ``clearance.csv``),
flown by the offline runner with sensor noise off:

- ``step``: 0.5 g Nz command held 8 s, then released;
- ``pull2g``: 2 g total (1 g increment) for 3 s, then released;
- ``full_aft``: an 8 g command (full aft stick) held 8 s;
- ``turn4g``: roll to about 75 deg of bank, a 4 g command (3 g increment) for 8 s while the speed
  bleeds, roll back out.

Criteria (``CRITERIA``): overshoot <= 15 % of a step whose alpha stays below 20 deg;
|error| <= 0.02 g 5 s after the step (only the step is held 5 s, the 2 g pull is released at
3 s); sustained-g tracking |error| <= 0.05 g over the last 0.1 s of the held command (item 5);
|Nz - command| <= 0.05 g from 3 s after a release to the end (a 3 s window: the step's
flight ends at 15 s, the pull's at 10 s; later the 1-g hold in the climb drifts, README);
alpha <= limit + 2 deg; no
departure: |beta| <= 5 deg, bank within 5 deg of wings level from 6 s after the roll-out to the
end (18.2-22 s). The three tracking errors (``APART``) are judged where the aircraft could make
the command at alpha <= 20 deg at every sample of their window (from the step to 5 s after it;
the whole hold; from 3 s after the release on) at the speed it flies (``_load_available_g``,
the AoA limiter's on-board model: issue 11 asks for tracking "while the aircraft can still
produce the load (alpha below ~20 deg)"); elsewhere the error is reported apart, with its
size, and in the strict count. Each run is a pure function of (point, manoeuvre).
"""

from __future__ import annotations

import csv
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from f16_sim.metrics import level_reading_g
from f16_sim.runner import run
from f16_sim.scenario import parse

MANOEUVRES = ("step", "pull2g", "full_aft", "turn4g")
FEASIBLE_ALPHA_DEG = 20.0
CRITERIA = {                                   # name -> (limit, sense, unit)
    "overshoot_pct": (15.0, "<=", "%"),
    "error_5s_g": (0.02, "<=", "g"),
    "sustained_error_g": (0.05, "<=", "g"),
    "release_error_g": (0.05, "<=", "g"),
    "alpha_excess_deg": (2.0, "<=", "deg"),
    "beta_max_deg": (5.0, "<=", "deg"),
    "bank_after_rollout_deg": (5.0, "<=", "deg"),
}
# a tracking criterion judged only where the aircraft could make the command at FEASIBLE_ALPHA_DEG
# or less; elsewhere its error goes in this column, reported apart
APART = {"error_5s_g": "error_5s_infeasible_g", "sustained_error_g": "sustained_error_infeasible_g",
         "release_error_g": "release_error_infeasible_g"}


@dataclass(frozen=True)
class SweepPoint:
    index: int
    altitude_m: float
    mach: float
    xcg: float
    weight_factor: float


CLEARANCE_COLUMNS = ("index", "altitude_m", "mach", "xcg", "weight_factor", "status")


def points_from_clearance(csv_path: str | Path, n: int) -> list[SweepPoint]:
    """The first ``n`` points inside the envelope of a ``clearance.csv`` (``f16-clear``);
    InputError naming the file, the row and the column of a malformed one."""
    from f16_plant.loading import InputError

    out = []
    with Path(csv_path).open() as f:
        reader = csv.DictReader(f)
        missing = [c for c in CLEARANCE_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError(f"{csv_path}: missing column(s) {missing}: not a clearance.csv from f16-clear "
                             f"(columns {', '.join(CLEARANCE_COLUMNS)}, ...)")
        for line, row in enumerate(reader, start=2):
            if row["status"] not in ("pass", "FAIL"):
                continue
            try:
                vals = [float(row[c]) for c in CLEARANCE_COLUMNS[1:5]]
                index = int(row["index"])
            except (TypeError, ValueError):
                bad = next(c for c in CLEARANCE_COLUMNS[:5] if not _is_number(row[c]))
                raise InputError(f"{csv_path}: line {line}: '{bad}' = {row[bad]!r} is not a number") from None
            if not all(math.isfinite(v) for v in vals):
                raise InputError(f"{csv_path}: line {line}: non-finite value in {vals}")
            out.append(SweepPoint(index, *vals))
            if len(out) == n:
                break
    return out


def _is_number(text) -> bool:
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def _inputs(kind: str) -> tuple[list[dict], float, float]:
    """(inputs, duration s, release time s) of a manoeuvre."""
    nz = {"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0}
    roll = {"channel": "roll_rate_cmd_rps", "kind": "pulse", "duration_s": 2.2}
    if kind == "step":
        return [nz | {"amplitude": 0.5, "duration_s": 8.0}], 15.0, 9.0
    if kind == "pull2g":
        return [nz | {"amplitude": 1.0, "duration_s": 3.0}], 10.0, 4.0
    if kind == "full_aft":
        return [nz | {"amplitude": 8.0, "duration_s": 8.0}], 10.0, math.inf
    if kind == "turn4g":
        return ([roll | {"start_s": 1.0, "amplitude": 0.6}, nz | {"start_s": 1.5, "amplitude": 3.0,
                                                                  "duration_s": 8.0},
                 roll | {"start_s": 10.0, "amplitude": -0.6}], 22.0, math.inf)
    raise ValueError(f"unknown manoeuvre {kind!r}; known: {list(MANOEUVRES)}")


def fly_point(args: tuple[SweepPoint, str, str | None]) -> dict:
    """Fly one manoeuvre at one point; returns its row (inputs, metrics, pass / fail)."""
    from f16_fcs.fcs import load_fcs_config
    from f16_fcs.schedule import load_schedule
    from f16_plant.atmosphere import isa1976

    pt, kind, schedule_path = args
    inputs, duration, t_rel = _inputs(kind)
    v = pt.mach * float(isa1976(pt.altitude_m)[3])
    sc = parse({"schema_version": 1, "name": f"sweep_{pt.index}_{kind}", "duration_s": duration,
                "initial": {"altitude_m": pt.altitude_m, "airspeed_mps": v, "xcg": pt.xcg,
                            "weight_factor": pt.weight_factor},
                "inputs": inputs, "sensors": {"noise": False}})
    logging.getLogger("f16_fcs").setLevel(logging.ERROR)
    row = {"index": pt.index, "altitude_m": pt.altitude_m, "mach": pt.mach, "xcg": pt.xcg,
           "weight_factor": pt.weight_factor, "manoeuvre": kind}
    try:
        r = run(sc, load_schedule(schedule_path) if schedule_path else None)
    except ValueError as e:                           # TrimError, EnvelopeError at the start
        return row | {"aborted": f"{type(e).__name__}: {str(e).splitlines()[0]}"}
    row["aborted"] = r.aborted
    level = level_reading_g(r)
    t, nz, cmd = r["t_s"], r["nz_g"], level + r["nz_cmd_limited_g"]
    alpha = np.degrees(r["alpha_rad"])
    limit = math.degrees(load_fcs_config().protection.alpha_limit_rad)
    row["alpha_max_deg"] = float(alpha.max())
    row["alpha_excess_deg"] = float(alpha.max() - limit)
    row["beta_max_deg"] = float(np.degrees(np.abs(r["beta_rad"])).max())
    if kind in ("step", "pull2g"):
        amp = {"step": 0.5, "pull2g": 1.0}[kind]
        held = (t > 1.0) & (t < t_rel)
        feasible = alpha[held].max() < FEASIBLE_ALPHA_DEG
        row["feasible"] = bool(feasible)
        if feasible:
            # the tracking errors are judged where the aircraft could make the command at
            # FEASIBLE_ALPHA_DEG or less from the step to the time judged (the on-board model at the
            # flown speed): a law that tracks badly flies low alpha, so the flown alpha alone
            # would judge a command beyond the aircraft
            can = _load_available_g(r, pt, held) >= cmd[held]
            t_held = t[held]
            row["overshoot_pct"] = float(100.0 * (nz[held].max() - level - amp) / amp)
            if t_rel - 1.0 >= 5.0:                    # held at least 5 s
                k = (t >= 5.95) & (t < 6.05)
                ok = bool(np.all(can[t_held < 6.05]))
                row["error_5s_g" if ok else "error_5s_infeasible_g"] = float(abs(np.mean(nz[k] - cmd[k])))
            k = (t >= t_rel - 0.1) & (t < t_rel)
            row["sustained_error_g" if np.all(can) else "sustained_error_infeasible_g"] = float(
                abs(np.mean(nz[k] - cmd[k])))
        after = t >= t_rel + 3.0
        if np.any(after):
            err = float(np.max(np.abs(nz[after] - cmd[after])))
            row["release_feasible"] = bool(np.all(_load_available_g(r, pt, after) >= cmd[after]))
            row["release_error_g" if row["release_feasible"] else "release_error_infeasible_g"] = err
    if kind == "turn4g":
        late = t > 18.2                                # 6 s after the roll-out ends
        if np.any(late):
            row["bank_after_rollout_deg"] = float(np.degrees(np.abs(r["phi_rad"][late])).max())
    failed = [c for c, (lim, _, _) in CRITERIA.items() if c in row and not row[c] <= lim]
    if row["aborted"]:
        failed.append("aborted")
    row["failed"] = " ".join(failed)
    return row


def _load_available_g(r, pt: SweepPoint, k: np.ndarray) -> np.ndarray:
    """Load factor (g) the aircraft could make at ``FEASIBLE_ALPHA_DEG`` at each sample ``k`` of
    flight ``r`` (its dynamic pressure, speed, static pressure, elevator, pitch rate; the on-board
    model of the AoA limiter, ``f16_fcs.protection.nz_at_alpha``)."""
    from f16_fcs.protection import nz_at_alpha

    from f16_plant import nominal

    params = nominal().with_weight_factor(pt.weight_factor).with_xcg(pt.xcg)
    prm, s_m2, mass = params.packed, params.wing_area_m2, params.mass_kg
    a = math.radians(FEASIBLE_ALPHA_DEG)
    cols = [r[n][k] for n in ("qbar_pa", "vt_mps", "ps_pa", "elevator_pos_rad", "q_rps")]
    return np.array([nz_at_alpha(a, *map(float, x), prm, s_m2, mass) for x in zip(*cols, strict=True)])


def run_sweep(points: list[SweepPoint], schedule_path: str | None = None, *, jobs: int = 1,
              progress: bool = True) -> list[dict]:
    """Every manoeuvre at every point (process pool for ``jobs`` > 1), in a fixed order."""
    import contextlib

    from f16_plant.parallel import process_pool
    from tqdm import tqdm

    work = [(p, k, schedule_path) for p in points for k in MANOEUVRES]
    with process_pool(jobs) if jobs > 1 else contextlib.nullcontext() as ex:
        it = ex.map(fly_point, work, chunksize=1) if ex else map(fly_point, work)
        return list(tqdm(it, total=len(work), desc="nonlinear sweep", unit="flight", disable=not progress))


SHORT = {"overshoot_pct": "os", "error_5s_g": "e5", "sustained_error_g": "sus", "release_error_g": "rel",
         "alpha_excess_deg": "alpha", "beta_max_deg": "beta", "bank_after_rollout_deg": "bank",
         "aborted": "abort"}


def write_sweep_map(rows: list[dict], path: Path) -> Path:
    """PNG: one panel per manoeuvre over (Mach, altitude): the flights that meet every criterion,
    those that miss one (labelled with the criteria missed, ``SHORT``), and what is not judged:
    the tracking of a step above 20 deg alpha, a release that leaves the aircraft too slow for the
    command below 20 deg alpha."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12, 9), sharex=True, sharey=True)
    for ax, kind in zip(axes.ravel(), MANOEUVRES, strict=True):
        mine = [r for r in rows if r["manoeuvre"] == kind]
        for label, pick, style in (
                ("meets every criterion", lambda r: not r["failed"], dict(c="tab:green", marker="o")),
                ("misses one", lambda r: bool(r["failed"]), dict(c="tab:red", marker="s"))):
            sel = [r for r in mine if pick(r)]
            ax.scatter([r["mach"] for r in sel], [r["altitude_m"] / 1000 for r in sel], s=36, label=label,
                       **style)
        apart = [r for r in mine if any(a in r for a in APART.values())]
        if apart:
            ax.scatter([r["mach"] for r in apart], [r["altitude_m"] / 1000 for r in apart], s=110,
                       facecolors="none", edgecolors="0.4", label="tracking not judged (too slow)")
        steep = [r for r in mine if r.get("feasible") is False]
        if steep:
            ax.scatter([r["mach"] for r in steep], [r["altitude_m"] / 1000 for r in steep], s=30, c="k",
                       marker="x", label=f"step above {FEASIBLE_ALPHA_DEG:g} deg alpha: tracking not judged")
        for r in mine:
            if r["failed"]:
                ax.annotate(",".join(SHORT.get(c, c) for c in r["failed"].split()),
                            (r["mach"], r["altitude_m"] / 1000), fontsize=6, xytext=(4, 3),
                            textcoords="offset points")
        ax.set_title(f"{kind}: {sum(not r['failed'] for r in mine)} of {len(mine)} meet every criterion",
                     fontsize=10)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("Mach")
    for ax in axes[:, 0]:
        ax.set_ylabel("altitude (km)")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _strict_pass(row: dict) -> bool:
    """The flight meets every criterion with each tracking error judged whatever the energy the
    aircraft has (``APART``)."""
    return not row["failed"] and all(row.get(a, 0.0) <= CRITERIA[c][0] for c, a in APART.items())


def write_sweep_report(rows: list[dict], out: Path) -> Path:
    """``out``/sweep.csv (one row per flight), sweep.md (worst case per criterion, where) and
    sweep_map.png (``write_sweep_map``)."""
    out.mkdir(parents=True, exist_ok=True)
    keys = ["index", "altitude_m", "mach", "xcg", "weight_factor", "manoeuvre", "aborted", "feasible",
            "release_feasible", "alpha_max_deg", *CRITERIA, *APART.values(), "failed"]
    with (out / "sweep.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    n_pts = len({r["index"] for r in rows})
    lines = ["# Nonlinear sweep of the flown schedule", "",
             f"{n_pts} clearance points x {len(MANOEUVRES)} manoeuvres ({', '.join(MANOEUVRES)}), offline "
             "runner, sensor noise off. Criteria of issue 11 (see `f16_sim.sweep`).", "",
             f"**{sum(not r['failed'] for r in rows)} of {len(rows)} flights meet every criterion.**", "",
             "| criterion | limit | flights meeting it | worst | where |", "|---|---|---|---|---|"]
    for c, (lim, sense, unit) in CRITERIA.items():
        have = [r for r in rows if c in r]
        if not have:
            continue
        worst = max(have, key=lambda r: r[c])
        where = (f"#{worst['index']} {worst['manoeuvre']}: h {worst['altitude_m']:.0f} m, "
                 f"M {worst['mach']:.3f}, xcg {worst['xcg']:.3f}, W {worst['weight_factor']:.3f}")
        lines.append(f"| {c} | {sense} {lim:g} {unit} | {sum(r[c] <= lim for r in have)}/{len(have)} | "
                     f"{worst[c]:.3g} {unit} | {where} |")
    windows = [f"{k} {_inputs(k)[1] - _inputs(k)[2] - 3.0:g} s" for k in MANOEUVRES
               if math.isfinite(_inputs(k)[2])]
    lines += ["", "release_error_g is judged from 3 s after the release to the end of the flight "
              f"({', '.join(windows)}); later errors are not measured (a 1-g command held in the "
              "climb drifts on: README, "
              "\"The release windows are finite\")."]
    apart = []
    for c, a in APART.items():
        beyond = [r for r in rows if a in r]
        if beyond:
            worst = max(beyond, key=lambda r: r[a])
            apart.append(f"{c} of {len(beyond)} (up to {worst[a]:.3g} g, #{worst['index']} "
                         f"{worst['manoeuvre']})")
    if apart:
        lines += ["", "Not judged, where at some time of the window judged (from the step to 5 s after it; "
                  "the whole hold; from 3 s after the release on) the command needs more than "
                  f"{FEASIBLE_ALPHA_DEG:g} deg alpha at the speed flown (the AoA limiter's on-board "
                  f"model), so it is beyond the aircraft: {'; '.join(apart)}. Judged like the others, "
                  f"{sum(_strict_pass(r) for r in rows)} of {len(rows)} flights would meet every criterion."]
    write_sweep_map(rows, out / "sweep_map.png")
    lines += ["", "![sweep map](sweep_map.png)", "",
              "Labels: " + ", ".join(f"{v} = {k}" for k, v in SHORT.items()) + "."]
    aborted = [r for r in rows if r.get("aborted")]
    lines += ["", f"Aborted flights (envelope limit or no trim): {len(aborted)}."]
    lines += [f"- #{r['index']} {r['manoeuvre']}: {r['aborted']}" for r in aborted[:20]]
    path = out / "sweep.md"
    path.write_text("\n".join(lines) + "\n")
    return path
