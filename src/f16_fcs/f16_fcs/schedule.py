"""The gain-schedule contract between ``f16_design`` (writes) and the control law (flies).

File: YAML, ``schema: f16_gain_schedule``, ``schema_version: 1``. Scheduling variables, on a
rectilinear grid, in this order: static pressure (Pa), Mach, xcg (fraction of c-bar), weight
factor (relative to the nominal weight). Static pressure and Mach are what the air-data system
measures, and with them qbar = 0.7 p M^2, so the grid spans the (qbar, Mach) envelope while
staying rectilinear. Each field in ``POINT_FIELDS`` is stored with its unit, its full shape
(grid shape + per-point shape) and its values flattened row-major. Loading checks every key,
shape, unit and value and raises ``ScheduleError`` naming the bad field. ``GainSchedule.at``
interpolates every field multilinearly and holds the edge value outside the grid (reported by
``clamped``).

Filters are stored as transfer-function coefficients, highest power first; the gains on their
states refer to the controllable-canonical realisation of ``scipy.signal.tf2ss``.
"""

from __future__ import annotations

import copy
import functools
import itertools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from f16_plant.loading import InputError, Strict, check, read_yaml
from pydantic import Field as PydField

from f16_fcs import compiled_schedule

SCHEMA = "f16_gain_schedule"
SCHEMA_VERSION = 4            # 2: theta washout constant; 3: no theta washout; 4: nz_trim_g
DEFAULT_SCHEDULE = Path(__file__).resolve().parent / "config" / "gain_schedule.yaml"

VARIABLES: tuple[tuple[str, str], ...] = (
    ("static_pressure_pa", "Pa"), ("mach", "1"), ("xcg", "c-bar"), ("weight_factor", "1"))

# name -> (unit, per-point shape; -1 = the same length at every point, fixed by the file)
POINT_FIELDS: dict[str, tuple[str, tuple[int, ...]]] = {
    "k_plant": ("rad per (m/s, rad, rad/s, rad)", (4,)),
    "k_elevator_dev": ("rad/rad", ()),
    "k_delay_dev": ("rad per unit state", ()),
    "k_shaping": ("rad per unit state", (3,)),
    "k_integral": ("rad/(g s)", ()),
    "shaping_num": ("1, coefficients of s^k", (4,)),
    "shaping_den": ("1, coefficients of s^k", (4,)),
    "generator_num": ("per g, coefficients of s^k", (6, -1)),
    "generator_den": ("1, coefficients of s^k", (-1,)),
    "model_omega_rad_s": ("rad/s", ()),
    "model_zeta": ("1", ()),
    "alpha_trim_rad": ("rad", ()),
    "elevator_trim_rad": ("rad", ()),
    "nz_trim_g": ("g", ()),                 # the accelerometer in the 1-g level trim: (g(h)/g0) cos(alpha)
    "throttle_trim": ("1", ()),
    "qbar_pa": ("Pa", ()),
}
CONSTANTS: dict[str, str] = {"speed_term_g_per_mps": "g/(m/s)", "delay_s": "s",
                             "actuator_bandwidth_rad_s": "rad/s", "elevator_min_rad": "rad",
                             "elevator_max_rad": "rad", "elevator_rate_rad_s": "rad/s",
                             "stick_force_per_g_n": "N/g"}
# Physical plausibility of the values (their unit's range): the F-16 elevator travels +-25 deg at
# up to 60 deg/s (NASA TP-1538), the TP-1538 database spans alpha -10..45 deg, the stack's
# atmosphere and the design envelope bound the scheduling variables.
CONSTANT_RANGES: dict[str, tuple[float, float]] = {
    "speed_term_g_per_mps": (-0.1, 0.0), "delay_s": (0.0, 0.5), "actuator_bandwidth_rad_s": (1.0, 1000.0),
    "elevator_min_rad": (-math.radians(45.0), 0.0), "elevator_max_rad": (0.0, math.radians(45.0)),
    "elevator_rate_rad_s": (0.1, math.radians(300.0)), "stick_force_per_g_n": (1.0, 200.0)}
BREAKPOINT_RANGES: dict[str, tuple[float, float]] = {
    "static_pressure_pa": (1000.0, 110000.0), "mach": (0.05, 1.2), "xcg": (0.0, 1.0),
    "weight_factor": (0.3, 3.0)}
FIELD_RANGES: dict[str, tuple[float, float]] = {
    "alpha_trim_rad": (-math.radians(10.0), math.radians(45.0)), "throttle_trim": (0.0, 1.0),
    "nz_trim_g": (0.5, 1.1),
    "qbar_pa": (1.0, 100000.0), "model_omega_rad_s": (0.1, 50.0), "model_zeta": (0.05, 2.0)}
MEASUREMENTS = ("vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g")
GENERATOR_OUTPUTS = ("elevator_ff_rad", "vt_ref_mps", "alpha_ref_rad", "q_ref_rps", "theta_ref_rad",
                     "nz_target_g")


_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class ScheduleError(InputError):
    """The schedule file is malformed or implausible; the message names the field (the stack's
    one input-error type, ``f16_plant.loading.InputError``)."""


@dataclass
class GainSchedule:
    """Breakpoints per variable, per-point field arrays (grid shape + point shape), constants,
    per-point records (design status, targets, achieved margins) and free metadata."""

    breakpoints: dict[str, np.ndarray]
    fields: dict[str, np.ndarray]
    constants: dict[str, float]
    points: list[dict] = field(default_factory=list)
    metadata: dict = field(default_factory=dict)
    _flat: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def grid_shape(self) -> tuple[int, ...]:
        return tuple(len(self.breakpoints[v]) for v, _ in VARIABLES)

    def validate(self) -> None:
        for name, _ in VARIABLES:
            b = self.breakpoints.get(name)
            if b is None:
                raise ScheduleError(f"scheduling variable {name!r} missing")
            if b.ndim != 1 or b.size == 0 or not np.all(np.isfinite(b)):
                raise ScheduleError(f"breakpoints of {name!r} must be a non-empty list of finite numbers")
            if np.any(np.diff(b) <= 0):
                raise ScheduleError(f"breakpoints of {name!r} must increase strictly")
        gs = self.grid_shape
        for name, (_, shape) in POINT_FIELDS.items():
            a = self.fields.get(name)
            if a is None:
                raise ScheduleError(f"field {name!r} missing")
            if a.shape[:4] != gs or len(a.shape) != 4 + len(shape) or any(
                    s != -1 and s != t for s, t in zip(shape, a.shape[4:])):
                want = gs + tuple("n" if s == -1 else s for s in shape)
                raise ScheduleError(f"field {name!r} has shape {a.shape}, expected {want}")
            if not np.all(np.isfinite(a)):
                raise ScheduleError(f"field {name!r} contains NaN or Inf")
        if self.fields["generator_num"].shape[-1] != self.fields["generator_den"].shape[-1]:
            raise ScheduleError("field 'generator_num' must have as many coefficients as 'generator_den'")
        for name in CONSTANTS:
            v = self.constants.get(name)
            if v is None or not math.isfinite(v):
                raise ScheduleError(f"constant {name!r} missing or not finite")
        self._check_plausible()

    def _check_plausible(self) -> None:
        """Values against their unit's physical range (a unit is not only a label: trim values
        in degrees under a 'rad' label, swapped limits, a negative delay or a generator that
        cannot run are refused, naming the field, the value and the range)."""
        c = self.constants
        for name, (lo, hi) in CONSTANT_RANGES.items():
            if not lo <= c[name] <= hi:
                raise ScheduleError(f"constant {name!r} = {c[name]:g} {CONSTANTS[name]} outside the "
                                    f"plausible range [{lo:g}, {hi:g}]")
        if not c["elevator_min_rad"] < 0.0 < c["elevator_max_rad"]:
            raise ScheduleError(f"elevator limits must satisfy elevator_min_rad < 0 < elevator_max_rad, got "
                                f"[{c['elevator_min_rad']:g}, {c['elevator_max_rad']:g}] rad")
        for name, (lo, hi) in BREAKPOINT_RANGES.items():
            b = self.breakpoints[name]
            if b.min() < lo or b.max() > hi:
                raise ScheduleError(f"breakpoints of {name!r} [{b.min():g} .. {b.max():g}] outside the "
                                    f"plausible range [{lo:g}, {hi:g}] {dict(VARIABLES)[name]}")
        lims = dict(FIELD_RANGES, elevator_trim_rad=(c["elevator_min_rad"], c["elevator_max_rad"]))
        for name, (lo, hi) in lims.items():
            a = self.fields[name]
            bad = np.argwhere((a < lo) | (a > hi))
            if len(bad):
                i = tuple(int(x) for x in bad[0])
                raise ScheduleError(f"field {name!r} = {float(a[i]):g} {POINT_FIELDS[name][0]} at grid index "
                                    f"{list(i)} outside [{lo:g}, {hi:g}] ({len(bad)} values)")
        for name in ("generator_den", "shaping_den"):
            den = self.fields[name].reshape(-1, self.fields[name].shape[-1])
            for k, d in enumerate(den):
                poles = np.roots(d) if d[0] != 0.0 else np.array([math.inf])
                if not np.all(np.real(poles) < 0.0):
                    idx = list(np.unravel_index(k, self.grid_shape))
                    raise ScheduleError(f"field {name!r} at grid index {[int(x) for x in idx]} is not a "
                                        f"stable filter (leading coefficient {d[0]:g}, poles "
                                        f"{np.round(poles, 4)})")

    # -- interpolation -------------------------------------------------------------------
    def _build(self) -> None:
        gs = self.grid_shape
        self._flat = np.ascontiguousarray(
            np.concatenate([self.fields[n].reshape(gs + (-1,)) for n in POINT_FIELDS], axis=-1), dtype=float)
        self._axes = [np.asarray(self.breakpoints[v], dtype=float) for v, _ in VARIABLES]
        self._axes_flat = np.concatenate(self._axes)
        self._axis_len = np.array([len(a) for a in self._axes], dtype=np.int64)
        self._layout = [(n, self.fields[n].shape[4:]) for n in POINT_FIELDS]

    def at(self, static_pressure_pa: float, mach: float, xcg: float, weight_factor: float
           ) -> dict[str, np.ndarray]:
        """Every point field interpolated multilinearly at the flight condition (the edge value
        is held outside the grid). Same result as ``scipy.interpolate.RegularGridInterpolator``
        (method 'linear'; the unit test compares them), without its per-call overhead: the law
        re-interpolates ten times a second. The arithmetic is ``compiled_schedule.interpolate``,
        which the compiled loop calls too."""
        x = (static_pressure_pa, mach, xcg, weight_factor)
        if not all(math.isfinite(v) for v in x):
            raise ValueError(f"scheduling variables must be finite, got {list(x)}")
        if self._flat is None:
            self._build()
        flat = np.empty(self._flat.shape[-1])
        compiled_schedule.interpolate(self._flat, self._axes_flat, self._axis_len,
                                      np.array(x, dtype=float), flat)
        out, i = {}, 0
        for name, shp in self._layout:
            n = int(np.prod(shp)) if shp else 1
            out[name] = flat[i:i + n].reshape(shp) if shp else float(flat[i])
            i += n
        return out

    def corners(self, static_pressure_pa: float, mach: float, xcg: float, weight_factor: float
                ) -> list[tuple[tuple[int, ...], float]]:
        """(grid index, weight) of the nodes ``at`` blends at the flight condition: the cell's 2^4
        corners (fewer on a single-node axis; the edge cell, held, outside the grid) and their
        multilinear weights, which sum to 1."""
        x = (static_pressure_pa, mach, xcg, weight_factor)
        per_axis = []
        for v, (name, _) in zip(x, VARIABLES):
            ax = np.asarray(self.breakpoints[name], dtype=float)
            if len(ax) == 1:
                per_axis.append(((0, 1.0),))
                continue
            v = min(max(v, ax[0]), ax[-1])
            i = min(int(np.searchsorted(ax, v, side="right")) - 1, len(ax) - 2)
            t = (v - ax[i]) / (ax[i + 1] - ax[i])
            per_axis.append(((i, 1.0 - t), (i + 1, t)))
        return [(tuple(i for i, _ in c), math.prod(w for _, w in c)) for c in itertools.product(*per_axis)]

    def clamped(self, static_pressure_pa: float, mach: float, xcg: float, weight_factor: float
                ) -> list[str]:
        """Names of the scheduling variables outside the grid (held at the edge)."""
        x = (static_pressure_pa, mach, xcg, weight_factor)
        return [n for (n, _), v in zip(VARIABLES, x)
                if not self.breakpoints[n][0] <= v <= self.breakpoints[n][-1]]

    # -- file I/O ------------------------------------------------------------------------
    def to_dict(self) -> dict:
        self.validate()
        return {
            "schema": SCHEMA,
            "schema_version": SCHEMA_VERSION,
            **({"metadata": self.metadata} if self.metadata else {}),
            "constants": {n: {"value": float(self.constants[n]), "unit": u} for n, u in CONSTANTS.items()},
            "scheduling": [{"name": n, "unit": u, "breakpoints": [float(v) for v in self.breakpoints[n]]}
                           for n, u in VARIABLES],
            "fields": {n: {"unit": POINT_FIELDS[n][0], "shape": list(self.fields[n].shape),
                           "values": [float(v) for v in self.fields[n].ravel()]}
                       for n in POINT_FIELDS},
            "points": self.points,
        }

    def save(self, path: str | Path) -> None:
        text = yaml.dump(self.to_dict(), Dumper=_DUMPER, sort_keys=False, default_flow_style=None, width=100)
        Path(path).write_text("# F-16 longitudinal gain schedule; generated by f16-design, do not edit.\n"
                              + text)


class _Quantity(Strict):
    value: float
    unit: str


class _Variable(Strict):
    name: str
    unit: str
    breakpoints: list[float] = PydField(min_length=1)


class _Field(Strict):
    unit: str
    shape: list[int]
    values: list[float]


class ScheduleFile(Strict):
    """The file's structure (types, no unknown keys); ``from_dict`` checks names, units, shapes
    and values against the contract."""

    schema_name: Literal["f16_gain_schedule"] = PydField(alias="schema")
    schema_version: int
    metadata: dict = PydField(default_factory=dict)
    constants: dict[str, _Quantity]
    scheduling: list[_Variable]
    fields: dict[str, _Field]
    points: list[dict] = PydField(default_factory=list)


def _names(got, want, where: str) -> None:
    missing, unknown = [n for n in want if n not in got], [n for n in got if n not in want]
    if missing:
        raise ScheduleError(f"missing key {where + missing[0]!r}")
    if unknown:
        raise ScheduleError(f"unknown key {where + unknown[0]!r} (the contract has: {', '.join(want)})")


def from_dict(d: dict) -> GainSchedule:
    """Parse and validate a schedule dictionary (as read from YAML)."""
    if isinstance(d, dict) and d.get("schema_version") != SCHEMA_VERSION:
        raise ScheduleError(f"'schema_version' must be {SCHEMA_VERSION}, got {d.get('schema_version')!r}")
    try:
        f = check(ScheduleFile, d)
    except InputError as e:
        raise ScheduleError(str(e)) from None
    _names(f.constants, CONSTANTS, "constants.")
    constants = {}
    for name, unit in CONSTANTS.items():
        c = f.constants[name]
        if c.unit != unit:
            raise ScheduleError(f"unit mismatch in 'constants.{name}': {c.unit!r}, expected {unit!r}")
        constants[name] = c.value
    if [s.name for s in f.scheduling] != [n for n, _ in VARIABLES]:
        raise ScheduleError(f"'scheduling' must list the variables {[n for n, _ in VARIABLES]} in order")
    breakpoints = {}
    for s, (name, unit) in zip(f.scheduling, VARIABLES):
        if s.unit != unit:
            raise ScheduleError(f"unit mismatch in 'scheduling.{name}': {s.unit!r}, expected {unit!r}")
        breakpoints[name] = np.array(s.breakpoints)
    _names(f.fields, POINT_FIELDS, "fields.")
    fields = {}
    for name, (unit, _) in POINT_FIELDS.items():
        fd = f.fields[name]
        if fd.unit != unit:
            raise ScheduleError(f"unit mismatch in 'fields.{name}': {fd.unit!r}, expected {unit!r}")
        if not fd.shape or min(fd.shape) < 1:
            raise ScheduleError(f"field {name!r}: shape must be a list of positive integers, got {fd.shape}")
        if len(fd.values) != int(np.prod(fd.shape)):
            raise ScheduleError(f"field {name!r}: {len(fd.values)} values do not fill shape {fd.shape}")
        fields[name] = np.array(fd.values).reshape(fd.shape)
    gs = GainSchedule(breakpoints, fields, constants, list(f.points), f.metadata)
    gs.validate()
    return gs


def load_schedule(path: str | Path = DEFAULT_SCHEDULE) -> GainSchedule:
    """Load and validate a schedule file; errors name the file and the bad field. A file already
    read by this process (same path, size and modification time) is not parsed again: each call
    returns its own copy of the parsed schedule (the shipped one is 1.2 MB of YAML, 0.7 s to parse
    and 0.03 s to copy)."""
    p = Path(path)
    if not p.is_file():
        raise ScheduleError(f"{p}: no such schedule file (run f16-design to generate it)")
    st = p.stat()
    return copy.deepcopy(_parsed(str(p), st.st_size, st.st_mtime_ns))


@functools.lru_cache(maxsize=8)
def _parsed(path: str, size: int, mtime_ns: int) -> GainSchedule:
    """The schedule in ``path`` as parsed and validated (cached on the file's identity; an error
    is raised each time, never cached)."""
    try:
        return from_dict(read_yaml(Path(path), "schedule file"))
    except InputError as e:
        raise ScheduleError(str(e) if str(e).startswith(path) else f"{path}: {e}") from None
