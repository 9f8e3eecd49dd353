"""Clearance report: a CSV table (one row per drawn point), a Markdown summary (pass counts and
the worst case of every requirement with its location) and PNG maps of the worst cases."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from f16_design.clearance import GROUPS, ClearancePoint, ClearanceRun  # noqa: E402
from f16_design.report import _save  # noqa: E402

TRACKING_FIELDS = ("flown_3s_g", "flown_5s_g", "own_generator_3s_g", "own_generator_5s_g")
TRACKING_COLUMNS = tuple(f"step_error_{f}" for f in TRACKING_FIELDS)
TRACKING_LIMIT_PER_G = 0.04      # issue 11 item 7: 0.02 g 5 s after a 0.5 g step


def _excess_norm(p: ClearancePoint, g: str) -> float:
    r = p.worst(g)
    if r is None:
        return math.nan
    return r.excess / max(abs(r.check.limit), 1e-3)


def write_table(run: ClearanceRun, path: Path) -> None:
    """One row per draw: location, trim, status and, per requirement group, the worst value, its
    limit and where it occurs."""
    cols = ["index", "altitude_m", "mach", "xcg", "weight_factor", "alpha_trim_deg", "qbar_pa",
            "status", "clamped", "corner_alpha_spread_deg", "height_mode_real_1_s", "height_mode_imag_rad_s",
            *TRACKING_COLUMNS]
    for g in GROUPS:
        cols += [f"{g}_value", f"{g}_limit", f"{g}_passed", f"{g}_where"]
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for p in run.points:
            pt = p.point
            status = p.outside or ("pass" if p.passed else "FAIL")
            row = [p.index, f"{pt.altitude_m:.1f}", f"{pt.mach:.4f}", f"{pt.xcg:.4f}",
                   f"{pt.weight_factor:.4f}", f"{p.alpha_trim_deg:.3f}", f"{p.qbar_pa:.1f}", status,
                   " ".join(p.clamped), f"{p.corner_alpha_spread_deg:.3f}",
                   f"{p.height_mode.real:.6g}", f"{p.height_mode.imag:.6g}"]
            tr = p.tracking
            row += ([""] * 4 if tr is None else [f"{getattr(tr, f):.5g}" for f in TRACKING_FIELDS])
            for g in GROUPS:
                r = p.worst(g)
                row += (["", "", "", ""] if r is None else
                        [f"{r.check.value:.6g}", f"{r.check.limit:g}", r.check.passed, r.where])
            w.writerow(row)


def _where(p: ClearancePoint) -> str:
    pt = p.point
    return (f"h {pt.altitude_m:.0f} m, M {pt.mach:.3f}, xcg {pt.xcg:.3f}, W {pt.weight_factor:.3f} "
            f"(trim alpha {p.alpha_trim_deg:.1f} deg, qbar {p.qbar_pa / 1000:.1f} kPa)")


# Bins of the shortfall-region table: (label, value of a point, bin edges, unit)
REGION_BINS = (
    ("1-g trim alpha", lambda p: p.alpha_trim_deg, (0.0, 5.0, 10.0, 12.0, math.inf), "deg"),
    ("dynamic pressure", lambda p: p.qbar_pa / 1000.0, (0.0, 5.0, 10.0, math.inf), "kPa"),
    ("trim-alpha spread of the nodes it flies between", lambda p: p.corner_alpha_spread_deg,
     (0.0, 6.0, 9.0, 12.0, math.inf), "deg"),
)


def region_lines(ins: list[ClearancePoint]) -> list[str]:
    """The shortfalls by region: points and failures per bin of trim alpha, dynamic pressure
    and the trim-alpha spread of the cell's nodes, and the box the failing points span."""
    fails = [p for p in ins if not p.passed]
    if not fails:
        return []
    alpha, qbar = [p.alpha_trim_deg for p in fails], [p.qbar_pa / 1000.0 for p in fails]
    lines = ["", "## Where the shortfalls are", "",
             f"The {len(fails)} failing points lie at 1-g trim alpha {min(alpha):.1f}-{max(alpha):.1f} "
             f"deg and qbar {min(qbar):.1f}-{max(qbar):.1f} kPa. "
             "The spread is the max - min 1-g trim alpha of the grid nodes whose designs the law "
             "blends at the point (its cell's corners).", "",
             "| region | bin | points | fail | fail fraction | requirements failed there (points) |",
             "|---|---|---|---|---|---|"]
    for label, value, edges, unit in REGION_BINS:
        for lo, hi in zip(edges[:-1], edges[1:]):
            ps = [p for p in ins if lo <= value(p) < hi]
            if not ps:
                continue
            bad = [p for p in ps if not p.passed]
            groups: dict[str, int] = {}
            for p in bad:
                for g in sorted({r.group for r in p.requirements if not r.check.passed}):
                    groups[g] = groups.get(g, 0) + 1
            span = f">= {lo:g}" if math.isinf(hi) else f"{lo:g}-{hi:g}"
            lines.append(f"| {label} | {span} {unit} | {len(ps)} | {len(bad)} | {len(bad) / len(ps):.0%} | "
                         + (", ".join(f"{g} ({n})" for g, n in groups.items()) or "-") + " |")
    return lines


def height_lines(ins: list[ClearancePoint], limit_1_s: float) -> list[str]:
    """The height mode at every point (``clearance.height_mode``): not a requirement row, since the
    analysis model has no altitude state; the worst root, the median and how many points would
    meet ``limit_1_s``."""
    hs = [p for p in ins if math.isfinite(p.height_mode.real)]
    if not hs:
        return []
    worst = max(hs, key=lambda p: p.height_mode.real)
    re = np.array([p.height_mode.real for p in hs])
    n_ok, n_unstable = int(np.sum(re <= limit_1_s)), int(np.sum(re >= 0.0))
    lam = worst.height_mode
    t2 = math.log(2) / max(abs(lam.real), 1e-12)        # s, to double (unstable) or half amplitude
    return ["", "## Height mode (with the altitude state; not in the table above)", "",
            "The analysis model above has no altitude state. Added, with the law's altitude paths (the "
            "scheduled trims, and the trim reading it measures Nz from, are interpolated at the measured "
            "static pressure), the feedback loop's slowest "
            f"root is the height mode: at the {len(hs)} points {re.min():.2g} to {re.max():.2g} 1/s "
            f"(median {np.median(re):.2g}), worst {lam.real:.3g}{lam.imag:+.3g}j 1/s at {_where(worst)}. "
            f"{n_ok} of {len(hs)} points have it at or left of {limit_1_s:g} 1/s, {n_unstable} unstable. "
            "An Nz-command law without altitude feedback leaves the height neutral to first order; the "
            "density and thrust gradients with altitude make this slow root of it (time to "
            f"{'double' if lam.real > 0 else 'half'} amplitude {t2:.3g} s "
            "at the worst point). The stability requirement "
            "above is checked without the altitude state; the law has no altitude feedback to move this root "
            "further left, by design: it commands g, and the height is the pilot's (or an autopilot's)."]


def tracking_lines(ins: list[ClearancePoint]) -> list[str]:
    """The linear 1-g step of the flown law at every point (``clearance.Tracking``), and what part
    of its error the command generator's interpolation between the nodes makes."""
    ts = [p for p in ins if p.tracking is not None]
    if not ts:
        return []
    lim = TRACKING_LIMIT_PER_G

    def summary(field: str) -> str:
        e = np.array([getattr(p.tracking, field) for p in ts])
        nan = int(np.isnan(e).sum())
        e = e[~np.isnan(e)]
        if not e.size:
            return f"none computable ({nan} points)"
        return (f"{e.min():+.3f} to {e.max():+.3f} (median {np.median(e):+.3f})"
                + (f"; not computable at {nan} points (no generator of the design's settings there)"
                   if nan else ""))

    def n_ok(field: str, sel=ts) -> int:
        return sum(abs(getattr(p.tracking, field)) <= lim for p in sel)

    lines = ["", "## Command tracking of the flown law (linear; not a clearance requirement)", "",
             "Nz - command of the analysis model's response to a 1-g command step, per g. The issue's "
             f"tracking requirement (0.02 g 5 s after a 0.5 g step, judged on the nonlinear aircraft by "
             f"`f16-sweep`) is {lim:g} per g here. *Own generator*: the flown law with its command "
             "generator inverted from the point's own plant, as the design does at a node; the "
             "difference is what the multilinear blend of the nodes' generators costs.", "",
             f"| law | at 3 s | at 5 s | points within {lim:g} per g at 5 s |", "|---|---|---|---|",
             f"| flown (interpolated) | {summary('flown_3s_g')} | {summary('flown_5s_g')} | "
             f"{n_ok('flown_5s_g')}/{len(ts)} |",
             f"| flown, own generator | {summary('own_generator_3s_g')} | {summary('own_generator_5s_g')} | "
             f"{n_ok('own_generator_5s_g')}/{len(ts)} |", "",
             "| trim-alpha spread of the nodes it flies between | points | flown within | "
             "own generator within |",
             "|---|---|---|---|"]
    edges = next(e for label, _, e, _ in REGION_BINS if label.startswith("trim-alpha spread"))
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = [p for p in ts if lo <= p.corner_alpha_spread_deg < hi]
        if sel:
            rng = f">= {lo:g}" if math.isinf(hi) else f"{lo:g}-{hi:g}"
            lines.append(f"| {rng} deg | {len(sel)} | {n_ok('flown_5s_g', sel)} | "
                         f"{n_ok('own_generator_5s_g', sel)} |")
    return lines


def write_maps(run: ClearanceRun, out: Path) -> list[str]:
    """Maps over (Mach, altitude) and (xcg, weight): the normalised worst excess of the margins,
    the short period and stability (red: failed), and the pass / fail map."""
    ins, outs = run.inside, [p for p in run.points if p.outside]
    if not ins:
        return []
    m = np.array([p.point.mach for p in ins])
    h = np.array([p.point.altitude_m for p in ins]) / 1000
    x = np.array([p.point.xcg for p in ins])
    wf = np.array([p.point.weight_factor for p in ins])
    names = []
    panels = [("gain_margin", "gain margin excess / limit"), ("phase_margin", "phase margin excess / limit"),
              ("disk_gain_margin", "disk GM excess / limit"), ("stability", "stability excess / |limit|"),
              ("cap", "CAP excess / limit"), ("zeta_sp", "zeta_sp excess / limit")]
    fig, axes = plt.subplots(2, 3, figsize=(14, 8), sharex=True, sharey=True)
    for ax, (g, title) in zip(axes.ravel(), panels):
        v = np.array([_excess_norm(p, g) for p in ins])
        sc = ax.scatter(m, h, c=np.clip(v, -1, 2), cmap="RdYlGn", vmin=-1, vmax=2, s=22, edgecolors="none")
        bad = v < 0
        ax.scatter(m[bad], h[bad], facecolors="none", edgecolors="k", s=60, linewidths=1.2, label="fails")
        if outs:
            ax.scatter([p.point.mach for p in outs], [p.point.altitude_m / 1000 for p in outs], marker="x",
                       c="0.7", s=12, label="outside the envelope")
        ax.set_title(title, fontsize=10)
        fig.colorbar(sc, ax=ax)
    for ax in axes[1]:
        ax.set_xlabel("Mach")
    for ax in axes[:, 0]:
        ax.set_ylabel("altitude (km)")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    names.append(_save(fig, axes.ravel(), out, "clearance_map_mach_altitude.png"))

    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    ok = np.array([p.passed for p in ins])
    alpha = np.array([p.alpha_trim_deg for p in ins])
    views = ((m, h, "Mach", "altitude (km)"), (x, wf, "xcg (c-bar)", "weight factor"))
    for ax, (xs, ys, xl, yl) in zip(axes, views):
        sc = ax.scatter(xs[ok], ys[ok], c=alpha[ok], cmap="viridis", vmin=0, vmax=15, s=20, label="meets all")
        ax.scatter(xs[~ok], ys[~ok], c="r", marker="s", s=36, label="fails at least one")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.legend(fontsize=8)
    fig.colorbar(sc, ax=axes, label="1-g trim alpha (deg)")
    names.append(_save(fig, axes, out, "clearance_pass_fail.png", tight=False))
    return names


def write_clearance_report(run: ClearanceRun, out: Path) -> Path:
    """``out``/clearance.csv, clearance.md and the maps; returns the Markdown path."""
    out.mkdir(parents=True, exist_ok=True)
    write_table(run, out / "clearance.csv")
    figs = write_maps(run, out)
    ins = run.inside
    st = run.settings
    n_pass = sum(p.passed for p in ins)
    lines = [
        "# Clearance of the flown gain schedule",
        "",
        f"Schedule `{Path(run.schedule_path).name}`, seed {st.seed}: {len(ins)} random points inside the "
        f"envelope (1-g trim alpha <= {st.trim_alpha_max_deg:g} deg) of {len(run.points)} drawn in altitude "
        f"{st.altitude_m[0]:.0f}-{st.altitude_m[1]:.0f} m, Mach {st.mach[0]:g}-{st.mach[1]:g}, xcg "
        f"{st.xcg[0]:g}-{st.xcg[1]:g}, weight {st.weight_factor[0]:g}-{st.weight_factor[1]:g}; "
        f"wall time {run.wall_time_s:.1f} s.",
        "",
        "Every point flies the schedule's *interpolated* law, analysed with the analysis model "
        "(actuator, sensors, exact 80 ms for classical margins, Pade 5 for eigenvalues and disk margins). "
        "Classical margins apply MIL-F-9490D Table III by band: crossings below 0.06 Hz need 4.5 dB / "
        "30 deg, crossings at or above it 6 dB / 45 deg.",
        "",
        f"**{n_pass} of {len(ins)} points meet every requirement.**",
        "",
        "| requirement | points meeting it | worst value | limit | where (loop / mode) | at |",
        "|---|---|---|---|---|---|",
    ]
    worst = run.worst_cases()
    for g, title in GROUPS.items():
        have = [p for p in ins if p.worst(g) is not None]
        if g not in worst:
            lines.append(f"| {title} | - | - | - | - | - |")
            continue
        p, r = worst[g]
        n_ok = sum(p2.worst(g).check.passed for p2 in have)
        lines.append(f"| {title} | {n_ok}/{len(have)} | {r.check.value:.4g} {r.check.unit} | "
                     f"{r.check.sense} {r.check.limit:g} | {r.where} | {_where(p)} |")
    stab = next((r.check.limit for p in ins for r in p.requirements if r.group == "stability"), 0.0)
    lines += height_lines(ins, stab)
    fails = [p for p in ins if not p.passed]
    if fails:
        lines += ["", "## Points that fail", "",
                  "| # | location | what fails (value vs limit) |", "|---|---|---|"]
        for p in fails:
            what = "; ".join(f"{r.check.name} {r.check.value:.3g} {r.check.unit} ({r.check.sense} "
                             f"{r.check.limit:g}, short by {r.check.shortfall:.3g} {r.check.unit}) "
                             f"at {r.where}"
                             for r in p.requirements if not r.check.passed)
            lines.append(f"| {p.index} | {_where(p)} | {what} |")
    lines += region_lines(ins)
    lines += tracking_lines(ins)
    clamped = [p for p in ins if p.clamped]
    if clamped:
        lines += ["", f"{len(clamped)} points lie outside the schedule's grid in "
                      f"{sorted({c for p in clamped for c in p.clamped})} (edge gains held; the FCS flags "
                      "this in its status)."]
    reasons: dict[str, int] = {}
    for p in run.points:
        if p.outside:
            key = "1-g trim alpha above the limit" if "above" in p.outside else "no 1-g trim"
            reasons[key] = reasons.get(key, 0) + 1
    if reasons:
        lines += ["", "Draws outside the envelope (not analysed): "
                  + ", ".join(f"{v} {k}" for k, v in reasons.items()) + "."]
    lines += ["", "Table: `clearance.csv` (one row per draw)."]
    lines += [""] + [f"![{f}]({f})" for f in figs]
    path = out / "clearance.md"
    path.write_text("\n".join(lines) + "\n")
    return path
