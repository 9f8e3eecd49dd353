"""AoA vane monitor: residual, range, rate, stuck and dropout checks; latched fault.

The residual is r = vane - alpha_hat, with alpha_hat the complementary-filter estimate, which
never uses the vane. A fault is declared when any check holds:
- residual: |r| > ``residual_threshold_rad`` for ``persistence_s``;
- range: the vane outside [``range_min_rad``, ``range_max_rad``];
- rate: |d vane / dt| > ``rate_max_rad_s`` on two consecutive samples (a vane cannot move that fast);
- stuck: the vane's spread over ``stuck_window_s`` below ``stuck_spread_rad`` while alpha_hat moves by
  more than ``stuck_motion_rad`` (a live vane always shows its noise);
- dropout: ``dropout_samples`` consecutive NaN / Inf samples.
The fault is latched (recovery rule: none in flight; ``reset()`` is the ground / pilot reset), and
its first cause is kept. Before that, ``suspect`` says the residual is over ``suspect_threshold_rad``
(with hysteresis down to ``suspect_clear_rad``): the estimator then feeds the law the estimate at
once, so the law does not fly a failing vane through the persistence time (issue 11: a 10 deg
bias flown for the 0.12 s to its declaration gave a 0.59 g switchover transient).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MonitorSettings:
    residual_threshold_rad: float = math.radians(3.0)
    suspect_threshold_rad: float = math.radians(2.0)
    suspect_clear_rad: float = math.radians(1.5)
    persistence_s: float = 0.10
    range_min_rad: float = math.radians(-20.0)
    range_max_rad: float = math.radians(90.0)
    rate_max_rad_s: float = math.radians(200.0)
    stuck_window_s: float = 0.4
    stuck_spread_rad: float = math.radians(0.005)
    stuck_motion_rad: float = math.radians(1.0)
    dropout_samples: int = 5


class VaneMonitor:
    def __init__(self, settings: MonitorSettings = MonitorSettings(), dt_s: float = 0.01):
        self.s, self.dt = settings, dt_s
        n = max(2, int(round(settings.stuck_window_s / dt_s)))
        self._vane = deque(maxlen=n)
        self._est = deque(maxlen=n)
        self.reset()

    def reset(self) -> None:
        self.failed = False
        self.cause = ""
        self.t_fail = math.nan
        self._over = 0
        self._suspect = False
        self._fast = 0
        self._nan = 0
        self._prev = math.nan
        self._vane.clear()
        self._est.clear()

    @property
    def suspect(self) -> bool:
        """Not declared, but the residual went over ``suspect_threshold_rad`` and has not come
        back below ``suspect_clear_rad`` (hysteresis)."""
        return not self.failed and self._suspect

    def update(self, t_s: float, vane: float, alpha_hat: float) -> bool:
        """Feed one frame; returns True while the vane is failed (latched)."""
        if self.failed:
            return True
        s = self.s
        cause = ""
        if not math.isfinite(vane):
            self._nan += 1
            if self._nan >= s.dropout_samples:
                cause = "dropout"
        else:
            self._nan = 0
            r = vane - alpha_hat
            if abs(r) > s.suspect_threshold_rad:
                self._suspect = True
            elif abs(r) <= s.suspect_clear_rad:
                self._suspect = False
            self._over = self._over + 1 if abs(r) > s.residual_threshold_rad else 0
            if self._over * self.dt >= s.persistence_s - 1e-9:
                cause = "residual"
            if not s.range_min_rad <= vane <= s.range_max_rad:
                cause = cause or "range"
            if math.isfinite(self._prev):
                self._fast = self._fast + 1 if abs(vane - self._prev) / self.dt > s.rate_max_rad_s else 0
                if self._fast >= 2:
                    cause = cause or "rate"
            self._prev = vane
            self._vane.append(vane)
            self._est.append(alpha_hat)
            if len(self._vane) == self._vane.maxlen:
                spread = float(np.ptp(self._vane))
                motion = float(np.ptp(self._est))
                if spread < s.stuck_spread_rad and motion > s.stuck_motion_rad:
                    cause = cause or "stuck"
        if cause:
            self.failed, self.cause, self.t_fail = True, cause, t_s
        return self.failed
