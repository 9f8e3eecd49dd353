"""Design grid: load the YAML config, trim every point, report every skipped point and why.

A point is (altitude m, Mach, xcg, weight factor); its true airspeed is Mach times the ISA speed
of sound. A point is skipped when its 1-g level trim fails (``TrimError``: the message names the
binding limit) or needs more alpha than ``trim_alpha_max_deg`` (the low-speed end of the grid).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from f16_plant.atmosphere import isa1976
from tqdm import tqdm

from f16_design.paths import DEFAULT_GRID  # noqa: F401  (re-exported: the grid file)
from f16_plant import TrimError, TrimResult, nominal, trim

_LIST_FIELDS = ("altitude_m", "mach", "xcg", "weight_factor")


@dataclass(frozen=True)
class DesignGrid:
    """Breakpoints (SI): altitude_m, mach, xcg (fraction of c-bar), weight_factor."""

    altitude_m: tuple[float, ...]
    mach: tuple[float, ...]
    xcg: tuple[float, ...]
    weight_factor: tuple[float, ...]
    trim_alpha_max_deg: float

    def points(self) -> list[GridPoint]:
        return [GridPoint(h, m, c, w) for w in self.weight_factor for c in self.xcg
                for h in self.altitude_m for m in self.mach]


@dataclass(frozen=True)
class GridPoint:
    altitude_m: float
    mach: float
    xcg: float
    weight_factor: float

    @property
    def airspeed_mps(self) -> float:
        return self.mach * isa1976(self.altitude_m)[3]

    def __str__(self) -> str:
        return (f"h={self.altitude_m:.0f} m, M={self.mach:.2f}, xcg={self.xcg:.2f}, "
                f"W={self.weight_factor:.2f}")


@dataclass(frozen=True)
class TrimmedPoint:
    point: GridPoint
    trim: TrimResult


@dataclass(frozen=True)
class SkippedPoint:
    point: GridPoint
    reason: str


def load_grid(path: str | Path = DEFAULT_GRID) -> DesignGrid:
    """Load and validate a grid YAML (``f16_design.config_schema.GridFile``); InputError naming
    the file, the field and the value otherwise."""
    from f16_plant.loading import load

    from f16_design.config_schema import GridFile

    g = load(path, GridFile, "design grid file")
    values = {n: tuple(getattr(g, n)) for n in _LIST_FIELDS}
    return DesignGrid(**values, trim_alpha_max_deg=g.trim_alpha_max_deg)


def trim_grid(grid: DesignGrid, *, progress: bool = True) -> tuple[list[TrimmedPoint], list[SkippedPoint]]:
    """1-g level trim at every grid point; returns (trimmed, skipped with reasons)."""
    trimmed, skipped = [], []
    base = nominal()
    for pt in tqdm(grid.points(), desc="trim grid", unit="pt", disable=not progress):
        params = base.with_weight_factor(pt.weight_factor).with_xcg(pt.xcg)
        try:
            tr = trim(params, altitude_m=pt.altitude_m, airspeed_mps=pt.airspeed_mps)
        except TrimError as e:
            skipped.append(SkippedPoint(pt, str(e)))
            continue
        alpha_deg = math.degrees(tr.alpha_rad)
        if alpha_deg > grid.trim_alpha_max_deg:
            skipped.append(SkippedPoint(pt, f"1-g trim alpha {alpha_deg:.1f} deg above the grid's "
                                            f"{grid.trim_alpha_max_deg:.1f} deg limit"))
            continue
        trimmed.append(TrimmedPoint(pt, tr))
    return trimmed, skipped
