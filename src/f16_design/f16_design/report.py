"""Design report: Markdown with PNG figures (Bode / Nichols with margins, margin and damping
maps, step responses, the effect of the target zeros, a table of every point)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from f16_plant.atmosphere import isa1976  # noqa: E402
from f16_plant.units import FT  # noqa: E402

from f16_design.analysis import AnalysisSettings, frequency_response, plant_side  # noqa: E402
from f16_design.clearance import FlownPoint, analyse_flown  # noqa: E402
from f16_design.controller import linear_controller, model_step_response  # noqa: E402
from f16_design.design import PointDesign, plant_at  # noqa: E402
from f16_design.grid import GridPoint  # noqa: E402
from f16_design.run import DesignRun  # noqa: E402

GROUPS = (("GM", "gain"), ("PM", "phase margin"), ("DGM", "disk"), ("zeta_sp", "short-period damping"),
          ("CAP", "CAP"), ("slow", "slow mode"), ("stable", "stable"))


def _worst_margins(d: PointDesign) -> tuple[float, str, float, str]:
    gm = min(((min(m.gain_increase_db, m.gain_reduction_db), k) for k, m in d.analysis.margins.items()))
    pm = min(((m.phase_margin_deg, k) for k, m in d.analysis.margins.items()))
    return gm[0], gm[1], pm[0], pm[1]


def _group_pass(d_checks, key: str) -> str:
    cs = [c for c in d_checks if key in c.name]
    if not cs:
        return "-"
    return "ok" if all(c.passed for c in cs) else "**FAIL**"


def _loop_response(d: PointDesign, st: AnalysisSettings, w: np.ndarray) -> np.ndarray:
    """Actuator-input loop L_u(jw) with the exact delay, evaluated as in the margins."""
    _, _, plant = plant_at(d.point)                 # the analysis plant (LEF states)
    ag, bg, cg, _ = plant_side(plant, st)
    g = frequency_response(ag, bg, cg, np.zeros((cg.shape[0], 1)), w)[:, :, 0]
    g = g * np.exp(-1j * w * st.delay_s)[:, None]
    fb = linear_controller(d.law).feedback_part()
    kc = frequency_response(fb.a, fb.b_y, fb.c, fb.d_y, w)[:, 0, :]
    return -(kc * g).sum(axis=1)


def _save(fig, axes, out: Path, name: str, tight: bool = True) -> str:
    """Grid the axes, write the figure as ``out/name`` and close it; returns ``name``."""
    for a in axes:
        a.grid(True, which="both", alpha=0.3)
    if tight:
        fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def _fig_bode_nichols(run: DesignRun, picks: list[PointDesign], out: Path) -> str:
    w = np.logspace(-2, 2, 800)
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
    for d in picks:
        lw = _loop_response(d, run.cfg.analysis, w)
        mag = 20 * np.log10(np.abs(lw))
        ph = np.degrees(np.unwrap(np.angle(lw)))
        m = d.analysis.margins["actuator"]
        lab = (f"{d.point.altitude_m / FT:,.0f} ft M{d.point.mach:.2f}: PM {m.phase_margin_deg:.0f} deg, "
               f"GM {m.gain_increase_db:.1f} dB")
        ax[0].semilogx(w, mag, label=lab)
        ax[1].semilogx(w, ph)
        ax[2].plot(ph, mag)
    ax[0].axhline(0, color="k", lw=0.5)
    ax[0].set(xlabel="frequency (rad/s)", ylabel="|L_u| (dB)", title="Bode, loop broken at actuator input")
    ax[1].axhline(-180, color="k", lw=0.5)
    ax[1].set(xlabel="frequency (rad/s)", ylabel="phase (deg)")
    for k in range(-3, 1):
        ax[2].plot(-180 + 360 * k, 0, "r+", ms=12)
    ax[2].set(xlabel="phase (deg)", ylabel="gain (dB)", title="Nichols (exact 80 ms delay)", ylim=(-40, 40))
    ax[0].legend(fontsize=7)
    return _save(fig, ax, out, "bode_nichols.png")


def _fig_maps(run: DesignRun, out: Path) -> str:
    g = run.grid
    xcg = 0.30 if 0.30 in g.xcg else g.xcg[0]
    wf = g.weight_factor[0]
    quantities = (("worst PM (deg)", lambda d: _worst_margins(d)[2], 45.0),
                  ("worst GM (dB)", lambda d: _worst_margins(d)[0], 6.0),
                  ("zeta_sp", lambda d: d.analysis.short_period.zeta, 0.35),
                  ("CAP (1/(g s^2))", lambda d: d.analysis.cap, 0.28))
    fig, ax = plt.subplots(1, 4, figsize=(18, 4.2))
    for a, (title, fn, lim) in zip(ax, quantities):
        z = np.full((len(g.altitude_m), len(g.mach)), np.nan)
        for d in run.designs:
            if d.point.xcg == xcg and d.point.weight_factor == wf:
                z[g.altitude_m.index(d.point.altitude_m), g.mach.index(d.point.mach)] = fn(d)
        im = a.imshow(z, origin="lower", aspect="auto", cmap="viridis",
                      extent=(g.mach[0] - 0.05, g.mach[-1] + 0.05, -0.5, len(g.altitude_m) - 0.5))
        for i in range(z.shape[0]):
            for j in range(z.shape[1]):
                if math.isfinite(z[i, j]):
                    a.text(g.mach[j], i, f"{z[i, j]:.2f}" if z[i, j] < 10 else f"{z[i, j]:.0f}",
                           ha="center", va="center", fontsize=7,
                           color="red" if z[i, j] < lim else "white")
        a.set_yticks(range(len(g.altitude_m)), [f"{h / FT:,.0f}" for h in g.altitude_m])
        a.set(xlabel="Mach", ylabel="altitude (ft)", title=f"{title}, xcg {xcg}, W x{wf}")
        fig.colorbar(im, ax=a)
    return _save(fig, [], out, "maps.png")


def _fig_steps(picks: list[PointDesign], out: Path) -> str:
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.2))
    for d in picks:
        s = d.analysis.step
        lab = f"{d.point.altitude_m / FT:,.0f} ft M{d.point.mach:.2f}"
        line, = ax[0].plot(s.t_s, s.nz_g, label=lab)
        ax[0].plot(s.t_s, model_step_response(d.law, s.t_s), "--", color=line.get_color(), lw=0.8)
        ax[1].plot(s.t_s, np.degrees(s.q_rps), color=line.get_color())
        ax[2].plot(s.t_s, np.degrees(s.elevator_rad), color=line.get_color())
    ax[0].set(xlabel="time (s)", ylabel="Nz increment (g)", title="1-g command step (dashed: command model)")
    ax[1].set(xlabel="time (s)", ylabel="q (deg/s)")
    ax[2].set(xlabel="time (s)", ylabel="elevator (deg)")
    ax[0].legend(fontsize=7)
    return _save(fig, ax, out, "steps.png")


def _fig_zeros(d: PointDesign, out: Path) -> str:
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.4))
    caps = sorted({r.candidate.cap_target for r in d.candidates})
    for c in caps:
        rs = [r for r in d.candidates if r.candidate.cap_target == c]
        ax[0].scatter([r.cap for r in rs], [r.worst_phase_margin_deg for r in rs], label=f"CAP target {c}",
                      marker="o", s=[40 if r.feasible else 12 for r in rs])
        ax[1].scatter([r.candidate.a_over_theta2 + 0.05 * caps.index(c) for r in rs],
                      [r.worst_gain_margin_db for r in rs], s=[40 if r.feasible else 12 for r in rs])
    ch = d.candidate
    ax[0].axhline(45, color="r", lw=0.6)
    ax[0].axvline(0.28, color="r", lw=0.6)
    ax[0].plot(d.analysis.cap, min(m.phase_margin_deg for m in d.analysis.margins.values()), "k*", ms=14,
               label="chosen")
    ax[0].set(xscale="log", xlabel="closed-loop CAP (1/(g s^2))", ylabel="worst phase margin (deg)",
              title=f"target zeros vs margins, {d.point.altitude_m / FT:,.0f} ft M{d.point.mach:.2f}")
    ax[1].axhline(6, color="r", lw=0.6)
    ax[1].set(xlabel="long-period zero a_z * T_theta2", ylabel="worst gain margin (dB)",
              title=f"chosen: CAP target {ch.cap_target}, a_z T_theta2 {ch.a_over_theta2}")
    ax[0].legend(fontsize=7)
    return _save(fig, ax, out, "target_zeros.png")


def _picks(run: DesignRun) -> list[PointDesign]:
    nominal = [d for d in run.designs if d.point.xcg == 0.30 and d.point.weight_factor == 1.0] or run.designs
    nominal = sorted(nominal, key=lambda d: d.qbar_pa)
    idx = sorted({0, len(nominal) // 2, len(nominal) - 1})
    return [nominal[i] for i in idx]


def published_point_flown(run: DesignRun) -> FlownPoint:
    """What flies at the published point, 15 000 ft / 500 ft/s, xcg 0.30, nominal weight (between
    grid nodes): the schedule's interpolated law there, analysed."""
    h = 15000 * FT
    return analyse_flown(run.schedule, run.cfg, GridPoint(h, 500 * FT / float(isa1976(h)[3]), 0.30, 1.0))


def reference_point(run: DesignRun) -> PointDesign:
    """The grid design nearest 15 000 ft / 500 ft/s, xcg 0.30, nominal weight."""
    def distance(d: PointDesign) -> float:
        p = d.point
        return (abs(p.altitude_m - 4572) / 1000 + abs(p.airspeed_mps - 152.4) / 30 + abs(p.xcg - 0.30) * 10
                + abs(p.weight_factor - 1.0) * 10)
    return min(run.designs, key=distance)


def worst_cases(run: DesignRun) -> list[tuple[str, float, str]]:
    """(quantity, worst value, where) over every designed point."""
    rows = []

    def worst(name, fn, lowest=True):
        vals = [(fn(d), d) for d in run.designs]
        vals = [(v, d) for v, d in vals if math.isfinite(v)]
        if vals:
            v, d = (min if lowest else max)(vals, key=lambda t: t[0])
            rows.append((name, v, str(d.point)))

    def margin(d: PointDesign, loop: str, attr: str) -> float:
        m = d.analysis.margins.get(loop)
        return getattr(m, attr) if m else math.inf

    for loop in ("actuator", "vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g"):
        worst(f"gain-increase margin, {loop} (dB)", lambda d, lp=loop: margin(d, lp, "gain_increase_db"))
        worst(f"gain-reduction margin, {loop} (dB)", lambda d, lp=loop: margin(d, lp, "gain_reduction_db"))
        worst(f"phase margin, {loop} (deg)", lambda d, lp=loop: margin(d, lp, "phase_margin_deg"))
    worst("disk gain margin, actuator (dB)", lambda d: d.analysis.disk_gain_margin_db)
    worst("disk phase margin, actuator (deg)", lambda d: d.analysis.disk_phase_margin_deg)
    worst("zeta_sp (lowest)", lambda d: d.analysis.short_period.zeta)
    worst("zeta_sp (highest)", lambda d: d.analysis.short_period.zeta, lowest=False)
    worst("CAP (lowest)", lambda d: d.analysis.cap)
    worst("CAP (highest)", lambda d: d.analysis.cap, lowest=False)
    worst("slow-mode damping (lowest, oscillatory)", lambda d: min(
        [m.zeta for m in d.analysis.slow_modes if abs(m.eigenvalues[0].imag) > 1e-9], default=math.inf))
    worst("step overshoot (%, highest)", lambda d: d.analysis.step.overshoot_pct, lowest=False)
    worst("step rise time (s, longest)", lambda d: d.analysis.step.rise_time_s, lowest=False)
    worst("|Nz error at 5 s| (g, largest)", lambda d: abs(d.analysis.step.error_at_5s_g), lowest=False)
    return rows


def write_report(run: DesignRun, out_dir: str | Path, schedule_path: str | Path) -> Path:
    """Write ``report.md`` and its figures into ``out_dir``; returns the report path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    picks = _picks(run)
    ref = reference_point(run)
    pub = published_point_flown(run)
    figs = {"bode": _fig_bode_nichols(run, picks, out), "maps": _fig_maps(run, out),
            "steps": _fig_steps(picks, out), "zeros": _fig_zeros(ref, out)}
    n_pass = sum(d.passed for d in run.designs)
    filled = [p for p in run.schedule.points if p["status"] == "filled"]
    cells_ok = sum(c.passed for c in run.cells)
    cells_in = [c for c in run.cells if not c.outside]
    version = run.schedule.metadata.get("version", "?")
    try:
        shown = Path(schedule_path).resolve().relative_to(Path.cwd())
    except ValueError:
        shown = Path(schedule_path)
    L = [f"# F-16 longitudinal EMF design report (f16_design {version})", "",
         f"Schedule: `{shown}`. Grid: {len(run.grid.points())} nodes; {len(run.designs)} designed, "
         f"{len(run.skipped)} skipped (listed below), {len(filled)} filled from a neighbour. "
         f"Design of the points: {run.design_time_s:.1f} s, whole run {run.wall_time_s:.1f} s.", "",
         f"**Requirements met at {n_pass} of {len(run.designs)} designed points; at {cells_ok} of "
         f"{len(cells_in)} cell centres (inside the trim envelope) with interpolated gains.** "
         "Every shortfall is listed with its size.",
         "", "Requirements (80 ms delay in the loop): every feedback-loop eigenvalue real part <= "
         f"{run.cfg.requirements.stability_real_max_1_s:g} 1/s; GM >= 6 dB both ways and PM >= 45 deg at the "
         "actuator input and at each sensor break, crossings below 0.06 Hz (0.38 rad/s) against MIL-F-9490D "
         "Table III's 4.5 dB / 30 deg for that band; disk GM >= 6 dB at the actuator input; zeta_sp "
         "0.35..1.30; CAP 0.28..3.6 1/(g s^2); every slow oscillatory mode zeta >= 0.04. Between the nodes "
         "the same requirements are checked at seeded random points by `f16-clear` (its report: "
         "`docs/clearance/clearance.md`). The analysis model has no altitude state; the height mode it "
         "leaves out (slower than the stability requirement at most points) is in the clearance report.", "",
         "## Worst cases over the envelope", "", "| quantity | worst | where |", "|---|---|---|"]
    L += [f"| {q} | {v:.3g} | {w} |" for q, v, w in worst_cases(run)]
    L += ["", f"## Every loop break at the published point, {pub.point} (500 ft/s)", "",
          "The shipped schedule's gains interpolated at this point (what the FCS flies there; not a "
          f"grid node); meets every requirement: {pub.passed}"
          + ("" if pub.passed else " - " + "; ".join(str(r.check) for r in pub.requirements
                                                     if not r.check.passed)) + ".", "",
          "| break | gain increase dB (at rad/s) | gain reduction dB (at rad/s) | PM deg | crossover rad/s |"
          " band |", "|---|---|---|---|---|---|"]
    for k, m in pub.analysis.margins.items():
        L.append(f"| {k} | {m.gain_increase_db:.2f} ({m.gain_increase_freq_rad_s:.3g}) | "
                 f"{m.gain_reduction_db:.2f} ({m.gain_reduction_freq_rad_s:.3g}) | "
                 f"{m.phase_margin_deg:.1f} | "
                 f"{m.crossover_rad_s:.3g} | {m.crossover_band} |")
    an = pub.analysis
    L += ["", f"Disk margins at the actuator input (Pade 5): {an.disk_gain_margin_db:.2f} dB, "
          f"{an.disk_phase_margin_deg:.1f} deg. Closed-loop short period "
          f"{an.short_period.wn_rad_s:.2f} rad/s, "
          f"zeta {an.short_period.zeta:.2f}, CAP {an.cap:.2f}; slow modes " +
          ", ".join(f"{m.wn_rad_s:.3f} rad/s zeta {m.zeta:.2f}" for m in an.slow_modes) + ". Command model "
          f"{pub.law.model_omega_rad_s:.2f} rad/s, zeta {pub.law.model_zeta:.2f}; "
          f"step: rise {an.step.rise_time_s:.2f} s, overshoot {an.step.overshoot_pct:.1f} %, settling "
          f"{an.step.settling_time_s:.2f} s, Nz error at 5 s {an.step.error_at_5s_g:+.4f} g; stick force "
          f"{an.stick_force_per_g_n:.1f} N/g, {an.stick_force_per_knot_n:+.4f} N/kt.",
          "", "## Loops, responses and the target zeros", "",
          f"![Bode and Nichols]({figs['bode']})", "",
          "Loop broken at the actuator input, exact 80 ms delay, at the lowest, middle and highest "
          "dynamic pressure of the nominal-CG designs.", "",
          f"![maps]({figs['maps']})", "", "Worst margin over all breaks, short-period damping and CAP over "
          "the envelope (xcg 0.30, nominal weight); red numbers miss the requirement.", "",
          f"![steps]({figs['steps']})", "", "Linear analysis model (Pade 5), 1-g command step; dashed: the "
          "command model M(s) delayed by 80 ms, which the feedback defends.", "",
          f"![target zeros]({figs['zeros']})", "",
          f"Every tuning candidate at {ref.point}: large markers meet every requirement with the tuning "
          "buffers. Moving the short-period zeros up (larger CAP target) raises the closed-loop CAP and "
          "costs phase margin; the long-period zero and the weight scale move the gain margins.", "",
          "## Every designed point", "",
          "| point | qbar kPa | chosen (CAP tgt, a_z T, scale, V_max) | worst GM dB (loop) "
          "| worst PM deg (loop) "
          "| DGM dB | zeta_sp | CAP | rise s | OS % | settle s | Nz err 5 s g | F_s/n N/g | F_s/kt N | " +
          " | ".join(g for g, _ in GROUPS) + " |",
          "|" + "---|" * (14 + len(GROUPS))]
    for d in sorted(run.designs, key=lambda d: (d.point.weight_factor, d.point.xcg, d.point.altitude_m,
                                                 d.point.mach)):
        gm, gml, pm, pml = _worst_margins(d)
        c = d.candidate
        an = d.analysis
        L.append(f"| {d.point} | {d.qbar_pa / 1e3:.1f} | {c.cap_target:g}, {c.a_over_theta2:g}, "
                 f"{c.weight_scale:g}, {c.speed_max_mps:g} | {gm:.1f} ({gml}) | {pm:.1f} ({pml}) | "
                 f"{an.disk_gain_margin_db:.1f} | "
                 f"{an.short_period.zeta:.2f} | {an.cap:.2f} | {an.step.rise_time_s:.2f} | "
                 f"{an.step.overshoot_pct:.1f} | {an.step.settling_time_s:.2f} | "
                 f"{an.step.error_at_5s_g:+.3f} | "
                 f"{an.stick_force_per_g_n:.1f} | "
                 f"{an.stick_force_per_knot_n:.4f} | "
                 + " | ".join(_group_pass(d.checks, k) for _, k in GROUPS) + " |")
    L += ["", "## Shortfalls at design points", ""]
    fails = [(d, c) for d in run.designs for c in d.failures]
    L += [f"- {d.point}: {c}" for d, c in fails] or ["none"]
    L += ["", "## Cell centres with interpolated gains", ""]
    cf = [c for c in cells_in if not c.passed]
    L.append(f"{len(run.cells)} cells; {len(cells_in)} centres trim inside the alpha limit and are "
             f"checked; {len(cells_in) - len(cf)} meet every requirement. Corners: designed nodes or nodes "
             "filled from a neighbour (count of designed corners in brackets).")
    for c in cf:
        L.append(f"- {c.point} (p_s {c.static_pressure_pa:.0f} Pa, {c.corners_designed}/16 designed): " +
                 "; ".join(str(x) for x in c.checks if not x.passed))
    L += ["", "## Skipped and filled grid nodes", ""]
    L += [f"- skipped {s.point}: {s.reason}" for s in run.skipped] or ["none"]
    L += [f"- filled h={p['altitude_m']:.0f} m M={p['mach']:.2f} xcg={p['xcg']:.2f} "
          f"W={p['weight_factor']:.2f} from node {p['filled_from']}" for p in filled]
    partners = [d for d in run.designs if d.designed_on is not None]
    tu = run.cfg.tuning
    L += ["", "## Nodes designed on an alpha-break partner", ""]
    brks = ", ".join(f"{b:g}" for b in tu.alpha_breaks_deg)
    L.append("none" if not partners else
             f"{len(partners)} nodes within {tu.alpha_break_window_deg:g} deg of the aero tables' alpha "
             f"breaks ({brks} deg), on the more stable side and next to a node across the break, are "
             f"designed on the plant at the same altitude, xcg and weight {tu.alpha_break_partner_deg:g} "
             "deg across it (at the Mach after 'on') and analysed on their own "
             "(`f16_design.design.break_partners`):")
    L += [f"- {d.point} (trim alpha {math.degrees(d.alpha_trim_rad):.1f} deg) on M={d.designed_on.mach:.3f}"
          for d in partners]
    settings = run.schedule.metadata.get("model_settings", {})
    L += ["", "## Model settings", "", "```", *[f"{k}: {v}" for k, v in settings.items()], "```", ""]
    path = out / "report.md"
    path.write_text("\n".join(L))
    return path
