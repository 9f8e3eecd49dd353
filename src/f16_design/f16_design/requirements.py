"""Pass / fail of every requirement at one design point, with the shortfall's size."""

from __future__ import annotations

import math
from dataclasses import dataclass

from f16_design.analysis import PointAnalysis
from f16_design.config import Requirements


@dataclass(frozen=True)
class Check:
    """One requirement: ``value`` against ``limit`` (``sense`` '>=' or '<='), in ``unit``."""

    name: str
    value: float
    limit: float
    sense: str
    unit: str

    @property
    def passed(self) -> bool:
        if not math.isfinite(self.value):
            return self.value == math.inf and self.sense == ">="
        return self.value >= self.limit if self.sense == ">=" else self.value <= self.limit

    @property
    def shortfall(self) -> float:
        """How far the value is on the wrong side of the limit (0 if passed), in ``unit``."""
        if self.passed:
            return 0.0
        if not math.isfinite(self.value):
            return math.inf
        return abs(self.value - self.limit)

    def normalised_shortfall(self) -> float:
        return min(self.shortfall / max(abs(self.limit), 1e-9), 10.0)

    def __str__(self) -> str:
        ok = "pass" if self.passed else f"FAIL by {self.shortfall:.3g} {self.unit}"
        return f"{self.name}: {self.value:.3g} {self.unit} ({self.sense} {self.limit:g}) {ok}"


def check_point(an: PointAnalysis, req: Requirements, *, buffer_gm_db: float = 0.0,
                buffer_pm_deg: float = 0.0, include_disk: bool = True) -> list[Check]:
    """Every requirement of issue 3 at one point (buffers raise the margin limits, for tuning)."""
    checks = [Check("closed-loop stability (minus the largest real part)",
                    -float(max(an.closed_loop_eigenvalues.real)), 0.0, ">=", "1/s")]
    gm, pm = req.gain_margin_db + buffer_gm_db, req.phase_margin_deg + buffer_pm_deg
    for loop, m in an.margins.items():
        where = "actuator input" if loop == "actuator" else f"{loop} sensor"
        checks.append(Check(f"gain-increase margin at {where}", m.gain_increase_db, gm, ">=", "dB"))
        checks.append(Check(f"gain-reduction margin at {where}", m.gain_reduction_db, gm, ">=", "dB"))
        checks.append(Check(f"phase margin at {where}", m.phase_margin_deg, pm, ">=", "deg"))
    if include_disk:
        checks.append(Check("disk gain margin at actuator input", an.disk_gain_margin_db,
                            req.disk_gain_margin_db + buffer_gm_db, ">=", "dB"))
    sp = an.short_period
    checks.append(Check("short-period damping (min)", sp.zeta, req.zeta_sp[0], ">=", ""))
    checks.append(Check("short-period damping (max)", sp.zeta, req.zeta_sp[1], "<=", ""))
    checks.append(Check("CAP (min)", an.cap, req.cap[0], ">=", "1/(g s^2)"))
    checks.append(Check("CAP (max)", an.cap, req.cap[1], "<=", "1/(g s^2)"))
    for mode in an.slow_modes:
        lam = mode.eigenvalues[0]
        if abs(lam.imag) > 1e-9:
            checks.append(Check(f"slow mode {abs(lam):.3f} rad/s damping", mode.zeta,
                                req.phugoid_zeta_min, ">=", ""))
    for c in checks:
        if math.isnan(c.value):
            checks[checks.index(c)] = Check(c.name + " (not found)", -math.inf, c.limit, c.sense, c.unit)
    return checks


def total_shortfall(checks: list[Check]) -> float:
    return sum(c.normalised_shortfall() for c in checks if not c.passed)
