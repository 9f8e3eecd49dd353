"""Summary metrics of a run (truth signals, controller rate)."""

from __future__ import annotations

import math

import numpy as np

from f16_sim.runner import RunResult

RATE_LIMIT_FRACTION = 0.98     # the actuator counts as rate-limited above 98 % of its rate limit


def step_metrics(r: RunResult, start_s: float, amplitude: float, window_s: float = 5.0) -> dict:
    """Nz response to an Nz-command step of ``amplitude`` g at ``start_s``: rise time 10-90 %,
    overshoot (% of the step), error at ``window_s`` after the step (mean of the 0.1 s around it,
    g), all from the true Nz increment over its value just before the step."""
    t, nz = r["t_s"], r["nz_g"]
    base = float(np.mean(nz[(t >= start_s - 0.2) & (t < start_s)])) if np.any(t < start_s) else float(nz[0])
    d = (nz - base) / amplitude
    k = (t >= start_s) & (t <= start_s + window_s + 0.05)
    tt, dd = t[k] - start_s, d[k]
    if len(tt) == 0:
        return {}
    t10 = tt[np.argmax(dd >= 0.1)] if np.any(dd >= 0.1) else math.nan
    t90 = tt[np.argmax(dd >= 0.9)] if np.any(dd >= 0.9) else math.nan
    near = np.abs(tt - window_s) <= 0.05
    err = (float(np.mean(dd[near])) - 1.0) * amplitude if np.any(near) else math.nan
    return {"rise_time_s": t90 - t10, "overshoot_pct": 100.0 * (float(dd.max()) - 1.0),
            f"error_at_{window_s:g}s_g": err}


def level_reading_g(r: RunResult) -> float:
    """The accelerometer's Nz (g) in the flight's 1-g level trim, (g(h)/g0) cos(alpha): 0.987 at
    8 200 m and 8.2 deg of alpha. The law's reference (``nz_trim_g`` of the schedule): a command
    is an increment over it, so a tracking error is Nz - (this + command)."""
    return float(r.trim["nz_g"])


def longest_true_s(mask: np.ndarray, dt_s: float) -> float:
    best = run = 0
    for m in mask:
        run = run + 1 if m else 0
        best = max(best, run)
    return best * dt_s


def oscillation_growth(x: np.ndarray, dt_s: float, floor: float = 0.005) -> float:
    """RMS of the signal high-passed by a 2 s moving average, last third over middle third, each
    floored at ``floor`` (g): 1 means no growth; above 1 an oscillation grows."""
    n = len(x)
    k = max(1, int(round(2.0 / dt_s)))
    if n < 3 * k:
        return math.nan
    hp = x - np.convolve(x, np.ones(k) / k, mode="same")
    hp = hp[k:-k]
    m = len(hp)
    a, b = hp[m // 3: 2 * m // 3], hp[2 * m // 3:]
    return max(float(np.sqrt(np.mean(b ** 2))), floor) / max(float(np.sqrt(np.mean(a ** 2))), floor)


def run_metrics(r: RunResult, rate_limit_rad_s: float) -> dict:
    """Metrics every scenario reports, plus the step metrics of each Nz-command step.
    ``max_abs_nz_error_g``: the largest |Nz - (Nz at t = 0 + limited command)| (g), the law's
    tracking error against the command it flew (after the AoA / g limits), measured from the
    flight's first sample, its trim reading (g(h)/g0) cos(alpha): 0.987 g at 8 200 m. (It was
    Nz - 1 - pilot command, 0.013 g off there and the limiter's cut counted as error.)"""
    t = r["t_s"]
    if len(t) < 2:
        return {"aborted": r.aborted or "no samples"}
    dt = float(t[1] - t[0])
    de = r["state_elevator_rad"]
    de_rate = np.abs(np.gradient(de, dt))
    cmd = r["nz_cmd_g"]
    m = {
        "aborted": r.aborted,
        "duration_s": float(t[-1] + dt),
        "nz_min_g": float(np.min(r["nz_g"])), "nz_max_g": float(np.max(r["nz_g"])),
        "max_abs_nz_error_g": float(np.max(np.abs(r["nz_g"] - r["nz_g"][0] - r["nz_cmd_limited_g"]))),
        "alpha_max_deg": math.degrees(float(np.max(r["alpha_rad"]))),
        "vt_min_mps": float(np.min(r["vt_mps"])), "vt_max_mps": float(np.max(r["vt_mps"])),
        "alt_change_m": float(r["alt_m"][-1] - r["alt_m"][0]),
        "bank_max_deg": math.degrees(float(np.max(np.abs(r["phi_rad"])))),
        "elevator_rate_limited_longest_s": longest_true_s(de_rate >= RATE_LIMIT_FRACTION * rate_limit_rad_s,
                                                          dt),
        "elevator_saturated_fraction": float(np.mean(r["elevator_saturated"])),
        "nz_oscillation_growth": oscillation_growth(r["nz_g"], dt),
        "input_faults_frames": int(np.count_nonzero(r["input_faults"])),
        "failsafe_frames": int(np.nansum(r.signals["failsafe"])) if "failsafe" in r.signals else 0,
        "wall_time_s": r.wall_time_s,
        "real_time_factor": float((t[-1] + dt) / r.wall_time_s) if r.wall_time_s > 0 else math.nan,
    }
    for s in r.scenario.segments:
        if s.channel in ("nz_cmd_g", "stick_force_n") and s.kind == "step" and s.start_s + 5.0 <= t[-1]:
            k0 = int(np.searchsorted(t, s.start_s + 0.5))
            amp = float(cmd[k0]) if s.channel == "stick_force_n" else s.amplitude   # in g
            for k, v in step_metrics(r, s.start_s, amp).items():
                m[f"step@{s.start_s:g}s_{k}"] = v
    return m
