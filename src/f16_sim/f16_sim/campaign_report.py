"""The campaign report (issue 14, item 4): a self-contained HTML page (the PNGs are embedded, so
it opens offline) plus the PNGs beside it: pass rate per criterion, the criteria's
distributions with their limits, the worst run of each criterion with its parameters, the
criterion with the lowest pass rate against its two most influential parameters (largest
|Spearman rank correlation|), the worst case's time history, and the worst-case search."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path

import numpy as np

from f16_sim.campaign import CRITERIA, Campaign, dispersed_scenario


def _columns(table) -> dict[str, np.ndarray]:
    """Numeric columns as float arrays (null -> NaN), the others as object arrays."""
    import pyarrow.types as pt

    out = {}
    for f in table.schema:
        col = table.column(f.name).to_pylist()
        if pt.is_floating(f.type) or pt.is_integer(f.type):
            out[f.name] = np.array([math.nan if v is None else v for v in col], dtype=float)
        else:
            out[f.name] = np.array(col, dtype=object)
    return out


def summary(table) -> dict:
    """Counts and per-criterion pass rates (over the runs the criterion applies to) and the worst
    run of each criterion."""
    c = _columns(table)
    ok = c["status"] == "ok"
    out = {"runs": len(ok), "inside": int(ok.sum()), "outside": int((~ok).sum()),
           "passed": int(np.sum(c["pass"][ok] == True)), "criteria": {}}  # noqa: E712 (object array)
    for k, (lim, unit, what) in CRITERIA.items():
        v = c[k][ok]
        applies = ~np.isnan(v)
        n = int(applies.sum())
        worst = None
        if n:
            i = int(np.flatnonzero(ok)[np.flatnonzero(applies)[np.argmax(v[applies])]])
            worst = {"run_id": int(c["run_id"][i]), "value": float(c[k][i]),
                     "scenario": str(c["scenario"][i]),
                     "params": {p[2:]: float(c[p][i]) for p in c if p.startswith("p_")}}
        out["criteria"][k] = {"limit": lim, "unit": unit, "what": what, "applies": n,
                              "pass": int(np.sum(v[applies] <= lim)), "worst": worst}
    return out


def influence(table, criterion: str, top: int = 2) -> list[tuple[str, float]]:
    """The parameters most correlated with ``criterion`` (|Spearman rho|, inside runs where it applies)."""
    from scipy.stats import spearmanr

    c = _columns(table)
    k = (c["status"] == "ok") & ~np.isnan(c[criterion])
    rho = []
    for p in (n for n in c if n.startswith("p_")):
        x = c[p][k]
        if k.sum() > 3 and np.ptp(x) > 0 and np.ptp(c[criterion][k]) > 0:
            rho.append((p[2:], float(spearmanr(x, c[criterion][k]).statistic)))
    return sorted(rho, key=lambda r: -abs(r[1]))[:top]


def _png(fig, path: Path) -> str:
    fig.savefig(path, dpi=90, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)
    return base64.b64encode(path.read_bytes()).decode()


def write_report(c: Campaign, table, out: Path, worst_cases: list[dict] = ()) -> Path:
    """``out``/report.html and its PNGs; returns the HTML path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    s = summary(table)
    col = _columns(table)
    ok = col["status"] == "ok"
    imgs = {}
    names = list(CRITERIA)
    crit = s["criteria"]
    rates = [crit[k]["pass"] / crit[k]["applies"] if crit[k]["applies"] else math.nan for k in names]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.bar(names, [100 * r for r in rates], color=["tab:green" if r == 1 else "tab:red" for r in rates])
    ax.set_ylabel("runs passing (%)")
    ax.set_ylim(0, 105)
    ax.tick_params(axis="x", rotation=35)
    ax.set_title(f"{c.name}: pass rate per criterion ({s['inside']} runs inside the envelope)")
    imgs["pass_rate"] = _png(fig, out / "pass_rate.png")

    shown = [k for k in names if s["criteria"][k]["applies"]]
    fig, axs = plt.subplots(math.ceil(len(shown) / 3), 3, figsize=(11, 2.6 * math.ceil(len(shown) / 3)))
    for ax, k in zip(np.ravel(axs), shown):
        v = col[k][ok]
        ax.hist(v[~np.isnan(v)], bins=30, color="tab:blue")
        ax.axvline(CRITERIA[k][0], color="tab:red", ls="--", label="limit")
        ax.set_xlabel(f"{k} ({CRITERIA[k][1]})")
    for ax in np.ravel(axs)[len(shown):]:
        ax.axis("off")
    fig.tight_layout()
    imgs["distributions"] = _png(fig, out / "distributions.png")

    worst_k = min((k for k in shown if k != "aborted"), key=lambda k: s["criteria"][k]["pass"]
                  / s["criteria"][k]["applies"], default=None)
    infl = influence(table, worst_k) if worst_k else []
    if len(infl) == 2:
        k = ok & ~np.isnan(col[worst_k])
        fig, ax = plt.subplots(figsize=(6, 4.5))
        sc = ax.scatter(col[f"p_{infl[0][0]}"][k], col[f"p_{infl[1][0]}"][k], c=col[worst_k][k], s=12,
                        cmap="viridis")
        fig.colorbar(sc, label=f"{worst_k} ({CRITERIA[worst_k][1]})")
        ax.set_xlabel(f"{infl[0][0]} (rho {infl[0][1]:+.2f})")
        ax.set_ylabel(f"{infl[1][0]} (rho {infl[1][1]:+.2f})")
        ax.set_title(f"{worst_k} against its two most influential parameters")
        imgs["influence"] = _png(fig, out / "influence.png")

    if worst_k and s["criteria"][worst_k]["worst"]:
        from f16_sim.runner import run

        w = s["criteria"][worst_k]["worst"]
        i = int(np.flatnonzero(col["run_id"] == w["run_id"])[0])
        scen = next(p for p in c.scenarios if Path(p).stem == w["scenario"])
        r = run(dispersed_scenario(scen, w["params"], int(col["sensor_seed"][i]), c.duration_s))
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
        a1.plot(r["t_s"], r["nz_g"], label="Nz")
        a1.plot(r["t_s"], 1 + r["nz_cmd_limited_g"], "--", label="command")
        a1.set_ylabel("g")
        a1.legend()
        a2.plot(r["t_s"], np.degrees(r["alpha_rad"]))
        a2.set_ylabel("alpha (deg)")
        a2.set_xlabel("t (s)")
        a1.set_title(f"worst {worst_k}: run {w['run_id']} ({w['scenario']}), "
                     f"{w['value']:.3g} {CRITERIA[worst_k][1]}")
        imgs["worst_history"] = _png(fig, out / "worst_history.png")

    def row(k: str, v: dict) -> str:
        w = v["worst"]
        cells = [k, html.escape(v["what"]), f"&le; {v['limit']:g} {v['unit']}", f"{v['pass']}/{v['applies']}"]
        if w is None:
            cells += ["", "", "", ""]
        else:
            params = ", ".join(f"{p} {x:.4g}" for p, x in w["params"].items())
            cells += [f"{w['value']:.4g}", str(w["run_id"]), html.escape(w["scenario"]), html.escape(params)]
        return "<tr>" + "".join(f"<td>{x}</td>" for x in cells) + "</tr>"

    rows = "".join(row(k, v) for k, v in s["criteria"].items())
    wc = "<h2>Worst-case search</h2>" if worst_cases else ""
    for w in worst_cases:
        params = ", ".join(f"{k} {v:.4g}" for k, v in w["params"].items())
        wc += (f"<p>differential evolution over the campaign's space, maximising {w['criterion']} - "
               f"limit: {w['violation']:+.4g} {CRITERIA[w['criterion']][1]} after {w['evaluations']} "
               f"evaluations; parameters {html.escape(params)}; scenario file "
               f"<code>{html.escape(Path(w['scenario']).name)}</code>.</p>")
    figs = "".join(f'<h2>{k.replace("_", " ")}</h2><img src="data:image/png;base64,{b}" alt="{k}">'
                   for k, b in imgs.items())
    page = (f"<!doctype html><html><head><meta charset='utf-8'><title>campaign {html.escape(c.name)}</title>"
            "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}"
            "td,th{border:1px solid #ccc;padding:3px 6px;font-size:90%}"
            "table{border-collapse:collapse}</style>"
            f"</head><body><h1>Campaign {html.escape(c.name)}</h1><p>{html.escape(c.description)}</p>"
            f"<p>{s['runs']} runs ({c.samples} {c.sampling} draws x {len(c.scenarios)} scenarios, "
            f"seed {c.seed}); "
            f"{s['inside']} inside the envelope, {s['outside']} outside (no 1-g trim or trim alpha above "
            f"{c.trim_alpha_max_deg:g} deg); {s['passed']} meet every criterion.</p>"
            "<table><tr><th>criterion</th><th>what</th><th>limit</th><th>pass</th><th>worst</th><th>run</th>"
            f"<th>scenario</th><th>its parameters</th></tr>{rows}</table>{wc}{figs}</body></html>")
    path = out / "report.html"
    path.write_text(page)
    return path
