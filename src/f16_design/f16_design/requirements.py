"""Pass / fail of every requirement at one design point, with the shortfall's size."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from f16_fcs.law_linear import LawPoint

from f16_design.analysis import LOW_BAND_RAD_S, PointAnalysis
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


# MIL-F-9490D Table III below 0.06 Hz (design-reference.md sec. 3.3)
LOW_BAND_GAIN_MARGIN_DB = 4.5
LOW_BAND_PHASE_MARGIN_DEG = 30.0

GROUPS: dict[str, str] = {
    "stability": "feedback-loop stability (largest closed-loop eigenvalue real part)",
    "command_path": "command-path poles (command generator, largest real part)",
    "gain_margin": "classical gain margin, both ways, actuator + every sensor break",
    "phase_margin": "classical phase margin, actuator + every sensor break",
    "disk_gain_margin": "disk gain margin at the actuator input",
    "zeta_sp": "closed-loop short-period damping",
    "cap": "closed-loop short-period CAP",
    "zeta_cmd": "commanded-response (command model) damping",
    "cap_cmd": "commanded-response (command model) CAP",
    "slow_zeta": "slow oscillatory modes damping",
}


@dataclass(frozen=True)
class Requirement:
    """One checked requirement: its group (``GROUPS``), where it was evaluated (loop and band,
    or mode) and the check."""

    group: str
    where: str
    check: Check

    @property
    def excess(self) -> float:
        """Signed distance to the limit in the check's unit, >= 0 when met."""
        c = self.check
        if not math.isfinite(c.value):
            return math.inf if (c.value > 0) == (c.sense == ">=") else -math.inf
        return c.value - c.limit if c.sense == ">=" else c.limit - c.value

    @property
    def normalised_excess(self) -> float:
        return self.excess / max(abs(self.check.limit), 1e-3)


def requirement_checks(an: PointAnalysis, req: Requirements, *, law: LawPoint | None = None,
                       n_alpha: float = math.nan, buffer_gm_db: float = 0.0, buffer_pm_deg: float = 0.0,
                       buffer_zeta: float = 0.0, buffer_cap_ratio: float = 1.0,
                       include_disk: bool = True) -> list[Requirement]:
    """Every requirement at one analysed point (the design nodes, the cell centres and the
    clearance points use this one list):
    - every eigenvalue of the feedback loop (what a gust or a model error sees) real part <=
      ``req.stability_real_max_1_s``, and with ``law`` the command generator's poles too (they
      shape the command response only; judged separately so the report says which one fails);
    - classical margins at the actuator input and every sensor break, both gain directions and
      phase, each crossing against its band (MIL-F-9490D Table III): below 0.06 Hz 4.5 dB / 30 deg,
      at or above it ``req.gain_margin_db`` / ``req.phase_margin_deg``; buffers (tuning) are added
      to every margin limit, ``buffer_zeta`` narrows the damping band on both sides and
      ``buffer_cap_ratio`` (>= 1) the CAP band by that factor;
    - disk gain margin at the actuator input (``include_disk``);
    - closed-loop short period zeta and CAP (Cat A Level 1), and with ``law`` the commanded
      response (the command model M(s)) too;
    - every slow oscillatory mode zeta >= ``req.phugoid_zeta_min``."""
    lam_fb = an.feedback_eigenvalues if len(an.feedback_eigenvalues) else an.closed_loop_eigenvalues
    worst = lam_fb[np.argmax(lam_fb.real)]
    out = [Requirement("stability", f"feedback loop, eigenvalue {worst:.3g}",
                       Check("closed-loop stable: largest feedback-loop eigenvalue real part",
                             float(worst.real), req.stability_real_max_1_s, "<=", "1/s"))]
    if law is not None and len(an.command_path_eigenvalues):
        g = an.command_path_eigenvalues[np.argmax(an.command_path_eigenvalues.real)]
        out.append(Requirement("command_path", f"command generator pole {g:.3g}",
                               Check("command-path pole real part", float(g.real), req.stability_real_max_1_s,
                                     "<=", "1/s")))
    for loop, m in an.margins.items():
        where = "actuator input" if loop == "actuator" else f"{loop} sensor"
        worst: dict[str, Requirement] = {}
        for kind, value, freq in m.crossings:
            low = math.isfinite(freq) and freq < LOW_BAND_RAD_S
            band = "below 0.06 Hz" if low else "0.06 Hz and above"
            if kind == "phase":
                group, unit = "phase_margin", "deg"
                limit = (LOW_BAND_PHASE_MARGIN_DEG if low else req.phase_margin_deg) + buffer_pm_deg
            else:
                group, unit = "gain_margin", "dB"
                limit = (LOW_BAND_GAIN_MARGIN_DB if low else req.gain_margin_db) + buffer_gm_db
            label = kind.replace("_", "-") + " margin"
            r = Requirement(group, f"{where}, {freq:.3g} rad/s ({band})",
                            Check(f"{label} at {where}, {freq:.3g} rad/s ({band})", value, limit, ">=", unit))
            if group not in worst or r.normalised_excess < worst[group].normalised_excess:
                worst[group] = r
        out += list(worst.values())
    if include_disk:
        out.append(Requirement("disk_gain_margin", "actuator input",
                               Check("disk gain margin at actuator input", an.disk_gain_margin_db,
                                     req.disk_gain_margin_db + buffer_gm_db, ">=", "dB")))
    sp = an.short_period
    zlo, zhi = req.zeta_sp[0] + buffer_zeta, req.zeta_sp[1] - buffer_zeta
    clo, chi = req.cap[0] * buffer_cap_ratio, req.cap[1] / buffer_cap_ratio
    cu = "1/(g s^2)"
    sp_where = f"closed-loop pair {sp.wn_rad_s:.3g} rad/s"
    out += [Requirement("zeta_sp", sp_where, Check("short-period damping (min)", sp.zeta, zlo, ">=", "")),
            Requirement("zeta_sp", sp_where, Check("short-period damping (max)", sp.zeta, zhi, "<=", "")),
            Requirement("cap", sp_where, Check("CAP (min)", an.cap, clo, ">=", cu)),
            Requirement("cap", sp_where, Check("CAP (max)", an.cap, chi, "<=", cu))]
    if law is not None:
        cap_cmd = law.model_omega_rad_s ** 2 / n_alpha
        zm = law.model_zeta
        cm = f"command model {law.model_omega_rad_s:.3g} rad/s"
        out += [Requirement("zeta_cmd", cm, Check("command-model damping (min)", zm, zlo, ">=", "")),
                Requirement("zeta_cmd", cm, Check("command-model damping (max)", zm, zhi, "<=", "")),
                Requirement("cap_cmd", cm, Check("command-model CAP (min)", cap_cmd, clo, ">=", cu)),
                Requirement("cap_cmd", cm, Check("command-model CAP (max)", cap_cmd, chi, "<=", cu))]
    for mode in an.slow_modes:
        lam = mode.eigenvalues[0]
        if abs(lam.imag) > 1e-9:
            out.append(Requirement("slow_zeta", f"slow mode {abs(lam):.3g} rad/s",
                                   Check(f"slow mode {abs(lam):.3f} rad/s damping", mode.zeta,
                                         req.phugoid_zeta_min, ">=", "")))
    return [r if not math.isnan(r.check.value) else
            Requirement(r.group, r.where + " (not found)",
                        Check(r.check.name + " (not found)", -math.inf, r.check.limit, r.check.sense,
                              r.check.unit))
            for r in out]


def check_point(an: PointAnalysis, req: Requirements, *, buffer_gm_db: float = 0.0,
                buffer_pm_deg: float = 0.0, buffer_zeta: float = 0.0, buffer_cap_ratio: float = 1.0,
                include_disk: bool = True) -> list[Check]:
    """The checks of ``requirement_checks`` (without the command model) as a flat list."""
    rs = requirement_checks(an, req, buffer_gm_db=buffer_gm_db, buffer_pm_deg=buffer_pm_deg,
                            buffer_zeta=buffer_zeta, buffer_cap_ratio=buffer_cap_ratio,
                            include_disk=include_disk)
    return [r.check for r in rs]


def total_shortfall(checks: list[Check]) -> float:
    return sum(c.normalised_shortfall() for c in checks if not c.passed)
