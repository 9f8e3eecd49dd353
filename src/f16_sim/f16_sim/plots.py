"""Time-history figure of a run (PNG)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from f16_sim.runner import RunResult  # noqa: E402


def plot_run(r: RunResult, path: str | Path) -> Path:
    t = r["t_s"]
    fig, ax = plt.subplots(3, 2, figsize=(13, 9), sharex=True)
    a = ax.ravel()
    a[0].plot(t, r["nz_g"], label="Nz (truth, accelerometer)")
    a[0].plot(t, 1.0 + r["nz_cmd_g"], "--", label="1 + command")
    a[0].plot(t, 1.0 + r["nz_target_g"], ":", label="1 + target (command model, delayed)")
    a[0].set_ylabel("Nz (g)")
    a[0].legend(fontsize=7)
    a[1].plot(t, np.degrees(r["alpha_rad"]), label="alpha truth")
    est = "alpha_hat_rad" in r.signals and np.any(np.isfinite(r["alpha_hat_rad"]))
    a[1].plot(t, np.degrees(r["meas_alpha_rad"]), lw=0.6, label="alpha vane")   # also after a fault
    if est:
        a[1].plot(t, np.degrees(r["alpha_hat_rad"]), "--", lw=0.8, label="alpha estimate")
        a[1].plot(t, np.degrees(r["alpha_used_rad"]), ":", lw=1.0, label="alpha used by the law")
        failed = np.asarray(r["vane_failed"]) > 0
        if failed.any():
            a[1].axvline(t[np.argmax(failed)], color="r", lw=0.6, label="vane failure declared")
    a[1].set_ylabel("alpha (deg)")
    a[1].legend(fontsize=7)
    a[2].plot(t, np.degrees(r["q_rps"]), label="q")
    a[2].plot(t, np.degrees(r["theta_rad"]), label="theta")
    a[2].plot(t, np.degrees(r["phi_rad"]), label="phi")
    a[2].set_ylabel("deg/s, deg")
    a[2].legend(fontsize=7)
    a[3].plot(t, np.degrees(r["state_elevator_rad"]), label="elevator")
    a[3].plot(t, np.degrees(r["state_aileron_rad"]), label="aileron")
    a[3].plot(t, np.degrees(r["state_rudder_rad"]), label="rudder")
    a[3].set_ylabel("surface (deg)")
    a[3].legend(fontsize=7)
    a[4].plot(t, r["vt_mps"])
    a[4].set_ylabel("V (m/s)")
    a4 = a[4].twinx()
    a4.plot(t, r["throttle_cmd"], "C1", lw=0.8)
    a4.set_ylabel("throttle", color="C1")
    a[5].plot(t, r["alt_m"])
    a[5].set_ylabel("altitude (m)")
    for x in a:
        x.grid(True, alpha=0.3)
    a[4].set_xlabel("time (s)")
    a[5].set_xlabel("time (s)")
    sc = r.scenario
    title = f"{sc.name}: {sc.description}" + (f"  [ABORTED {r.aborted}]" if r.aborted else "")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
