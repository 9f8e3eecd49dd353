"""The AoA estimator of the flight computer: model AoA + kinematic rate -> complementary filter,
vane monitor, model-bias learning, transient-free switchover (design-reference.md sec. 6).

Each frame (``step``), from the sensor sample (``f16_plant.sensors.SAMPLE_NAMES``):
1. pitch acceleration from the differentiated gyro (first-order filtered, ``rate_filter_s``), the
   accelerometer moved to the CG (lever arm), the model AoA from the Z force, the kinematic rate;
2. alpha_hat = complementary filter of (model AoA - learned bias) and the kinematic rate;
3. the monitor checks the vane against alpha_hat; while the vane is healthy (neither declared
   failed nor suspect) the model bias b = LPF_{bias_time_s}(alpha_model - vane) is learned, and
   frozen otherwise;
4. alpha_used, for the control law: the vane while healthy; from the first frame the vane is
   suspect (its residual over ``suspect_threshold``) or declared failed, alpha_hat + D
   exp(-(t - t_off) / fade_s), with D the vane-minus-estimate difference ``lookback_s`` before
   (the last value believed good), so the switch does not jump; back on the vane if the suspicion
   clears before a declaration.
Inputs are validated: a NaN / Inf in a channel the estimate needs holds its last good value.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from f16_plant.params import AircraftParams, nominal
from f16_plant.sensors import IS
from f16_plant.units import G0_MPS2

from f16_estimator.filter import ComplementaryFilter
from f16_estimator.kinematics import alpha_rate, cg_specific_force
from f16_estimator.model_aoa import ModelAoa
from f16_estimator.monitor import MonitorSettings, VaneMonitor

DEFAULT_ESTIMATOR = Path(__file__).resolve().parent / "config" / "estimator.yaml"
NEEDED = ("p_rps", "q_rps", "r_rps", "fx_mps2", "fy_mps2", "fz_mps2", "vt_mps", "qbar_pa", "beta_rad",
          "phi_rad", "theta_rad", "elevator_rad", "lef_rad")


@dataclass(frozen=True)
class EstimatorSettings:
    order: int = 2
    tau_s: float = 1.0
    zeta: float = 0.7
    cz_scale: float = 1.0
    bias_time_s: float = 20.0
    fade_s: float = 1.5
    lookback_s: float = 0.3
    rate_filter_s: float = 0.05
    monitor: MonitorSettings = field(default_factory=MonitorSettings)


def load_estimator_settings(path: str | Path = DEFAULT_ESTIMATOR, **overrides) -> EstimatorSettings:
    """The settings file (``EstimatorFile``) with ``overrides`` (``EstimatorOverrides``) applied;
    InputError naming the file, the field and the value otherwise."""
    from f16_plant.loading import check, load

    from f16_estimator.settings_schema import EstimatorFile, EstimatorOverrides

    f = load(path, EstimatorFile, "estimator settings file")
    over = check(EstimatorOverrides, overrides, "estimator overrides").given()
    mon = {k.replace("_deg_s", "_rad_s").replace("_deg", "_rad"): math.radians(v) if "_deg" in k else v
           for k, v in f.monitor.model_dump().items()}
    kw = f.model_dump(exclude={"schema_version", "monitor"}) | over
    return EstimatorSettings(**kw, monitor=MonitorSettings(**mon))


@dataclass
class EstimatorOutput:
    alpha_used_rad: float
    alpha_hat_rad: float
    alpha_model_rad: float
    residual_rad: float
    vane_failed: bool
    cause: str
    model_ok: bool
    vane_suspect: bool = False     # not declared, but the law flies the estimate (residual over 2 deg)


class AoaEstimator:
    def __init__(self, settings: EstimatorSettings = EstimatorSettings(), dt_s: float = 0.01,
                 params: AircraftParams | None = None):
        self.st, self.dt = settings, dt_s
        p = params or nominal()
        self.model = ModelAoa(p, settings.cz_scale)
        self.r_acc = np.array(p.accel_pos_b_m, dtype=float)
        self.filter = ComplementaryFilter(settings.tau_s, dt_s, order=settings.order, zeta=settings.zeta)
        self.monitor = VaneMonitor(settings.monitor, dt_s)
        self.bias = 0.0
        self._good = {n: math.nan for n in NEEDED}
        self._omega_prev = None
        self._omega_dot = np.zeros(3)
        self._hist = deque(maxlen=max(1, int(round(settings.lookback_s / dt_s))) + 1)
        self._delta = 0.0
        self._t_off = math.nan               # when the law left the vane (s), NaN while it flies it
        self.t = 0.0

    def step(self, sample: np.ndarray) -> EstimatorOutput:
        s = np.asarray(sample, dtype=float)
        for n in NEEDED:
            v = s[IS[n]]
            if math.isfinite(v):
                self._good[n] = v
        g = self._good
        omega = np.array([g["p_rps"], g["q_rps"], g["r_rps"]])
        if self._omega_prev is not None and np.all(np.isfinite(np.r_[omega, self._omega_prev])):
            k = self.dt / (self.st.rate_filter_s + self.dt)
            self._omega_dot += k * ((omega - self._omega_prev) / self.dt - self._omega_dot)
        self._omega_prev = omega          # (no gyro sample yet: the derivative waits for two)
        f_cg = cg_specific_force(np.array([g["fx_mps2"], g["fy_mps2"], g["fz_mps2"]]), omega,
                                 self._omega_dot, self.r_acc)
        guess = self.filter.alpha if self.filter.initialised else s[IS["alpha_rad"]]
        a_m, ok = self.model.solve(f_cg[2], g["qbar_pa"], g["vt_mps"], g["beta_rad"], g["elevator_rad"],
                                   g["lef_rad"], g["q_rps"], guess)
        a_hat_prev = self.filter.alpha if self.filter.initialised else (a_m - self.bias)
        a_dot = alpha_rate(a_hat_prev, g["beta_rad"], g["p_rps"], g["q_rps"], g["r_rps"], f_cg[0], f_cg[2],
                           g["theta_rad"], g["phi_rad"], g["vt_mps"], G0_MPS2)
        a_hat = self.filter.step(a_m - self.bias if ok else math.nan, a_dot)
        vane = float(s[IS["alpha_rad"]])
        failed = self.monitor.update(self.t, vane, a_hat)
        resid = vane - a_hat if math.isfinite(vane) else math.nan
        if not failed and not self.monitor.suspect:
            if ok and math.isfinite(vane):
                self.bias += self.dt / self.st.bias_time_s * ((a_m - vane) - self.bias)
            self._hist.append(resid)
            self._t_off = math.nan
            used = vane
        else:                                 # off the vane: declared, or its residual over the threshold
            if math.isnan(self._t_off):
                good = [x for x in self._hist if math.isfinite(x)]
                self._delta = good[0] if good else 0.0        # the oldest value in the buffer
                self._t_off = self.t
            used = a_hat + self._delta * math.exp(-(self.t - self._t_off) / self.st.fade_s)
        self.t += self.dt
        return EstimatorOutput(used, a_hat, a_m, resid, failed, self.monitor.cause, ok, self.monitor.suspect)


def warm_up(settings: EstimatorSettings | None = None, frames: int = 3) -> None:
    """Fly a throwaway estimator ``frames`` frames on ``f16_plant.warm.warm_up_sample`` so that
    its compiled kernels are loaded now, not in a flight's first frames (``f16_plant.warm``)."""
    from f16_plant.warm import warm_up_sample

    est = AoaEstimator(settings or load_estimator_settings(), 0.01, nominal())
    s = warm_up_sample()
    for _ in range(frames):
        est.step(s)
