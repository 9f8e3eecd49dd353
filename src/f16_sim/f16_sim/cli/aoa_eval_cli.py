"""f16-aoa-eval: evaluate the AoA estimator in the nonlinear closed loop (healthy vane, each vane
fault mid-manoeuvre, 30 min of nominal flight for false alarms); writes plots (true vs vane vs
estimate, residual and threshold, fault flag) and a metrics table."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from f16_plant.cli.entry import cli_entry


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="f16-aoa-eval", description=__doc__)
    p.add_argument("--out", type=Path, default=Path("out/aoa_eval"),
                   help="output directory (default: %(default)s)")
    p.add_argument("--short", action="store_true", help="skip the 30 min of false-alarm flights")
    p.add_argument("--tau-sweep", action="store_true",
                   help="only sweep the blending time constant and print the choice")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def plot(r, path: Path, threshold_deg: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    t = r["t_s"]
    fig, ax = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    ax[0].plot(t, np.degrees(r["alpha_rad"]), "k", label="true")
    ax[0].plot(t, np.degrees(r["meas_alpha_rad"]), lw=0.7, label="vane")
    ax[0].plot(t, np.degrees(r["alpha_hat_rad"]), label="estimate")
    ax[0].plot(t, np.degrees(r["alpha_used_rad"]), "--", label="fed to the law")
    ax[0].set_ylabel("alpha (deg)")
    ax[0].legend(fontsize=7)
    ax[1].plot(t, np.degrees(r["aoa_residual_rad"]), label="residual vane - estimate")
    for s in (1, -1):
        ax[1].axhline(s * threshold_deg, color="r", lw=0.7)
    ax[1].set_ylabel("deg")
    ax[1].legend(fontsize=7)
    ax[2].plot(t, r["vane_failed"], label="vane failed (latched)")
    ax[2].plot(t, r["nz_g"], label="Nz (g)")
    ax[2].legend(fontsize=7)
    ax[2].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.suptitle(r.scenario.name + ": " + r.scenario.description, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


@cli_entry("f16-aoa-eval")
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from f16_estimator.estimator import load_estimator_settings
    from tqdm import tqdm

    from f16_fcs import load_schedule
    from f16_sim.aoa_eval import evaluate

    if args.tau_sweep:
        from f16_sim.aoa_eval import tau_sweep
        sw = tau_sweep(load_schedule())
        print("| tau s | estimate RMS deg | peak deg | 0.2 deg/s bias settling s |\n|---|---|---|---|")
        for tau, row in sw["rows"].items():
            print(f"| {tau:g} | {row['est_rms_deg']:.3f} | {row['est_peak_deg']:.3f} | "
                  f"{row['bias_settling_s']:.1f} |")
        print(f"chosen tau: {sw['chosen_tau_s']} s (least RMS among those settling within 10 s)")
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=11 if args.short else 56, desc="aoa runs", unit="run", disable=args.quiet)
    res = evaluate(load_schedule(), long=not args.short, progress=lambda n: bar.update(1))
    bar.close()
    thr = math.degrees(load_estimator_settings().monitor.residual_threshold_rad)
    for name, r in res["runs"].items():
        plot(r, args.out / f"{name}.png", thr)
    m = res["metrics"]
    (args.out / "metrics.json").write_text(json.dumps(m, indent=1, default=float))
    cols = ["est_rms_deg", "est_peak_deg", "est_rms_after_fault_deg", "est_peak_after_fault_deg",
            "detection_latency_s", "used_rms_after_detection_deg", "used_peak_after_detection_deg",
            "nz_transient_g", "false_alarm", "alpha_max_deg", "flown_s", "false_alarms",
            "max_abs_residual_deg"]
    lines = ["| run | " + " | ".join(cols) + " |", "|" + "---|" * (len(cols) + 1)]
    for name, row in m.items():
        cells = ["-" if c not in row else (str(row[c]) if isinstance(row[c], bool) else f"{row[c]:.3g}")
                 for c in cols]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    (args.out / "metrics.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {args.out}/ (PNG per run, metrics.md, metrics.json)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
