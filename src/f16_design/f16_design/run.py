"""The whole offline design: grid -> point designs (parallel) -> schedule -> cell checks."""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

import f16_design
from f16_design.config import DEFAULT_DESIGN, DesignConfig, load_design_config
from f16_design.design import PointDesign, design_point_safe
from f16_design.grid import DEFAULT_GRID, DesignGrid, SkippedPoint, load_grid, trim_grid
from f16_design.schedule_build import CellCheck, build_schedule, cell_centre_checks
from f16_fcs.schedule import GainSchedule
from f16_plant import nominal


@dataclass
class DesignRun:
    grid: DesignGrid
    cfg: DesignConfig
    designs: list[PointDesign]
    skipped: list[SkippedPoint]
    schedule: GainSchedule
    cells: list[CellCheck]
    wall_time_s: float
    design_time_s: float


def run_design(grid_path: str | Path = DEFAULT_GRID, design_path: str | Path = DEFAULT_DESIGN, *,
               jobs: int = 1, progress: bool = True) -> DesignRun:
    """Design every grid point, build the schedule and check it at the cell centres."""
    t0 = time.perf_counter()
    grid = load_grid(grid_path)
    cfg = load_design_config(design_path, actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    trimmed, skipped = trim_grid(grid, progress=progress)
    work = [(t.point, cfg) for t in trimmed]
    t1 = time.perf_counter()
    if jobs > 1 and len(work) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as ex:
            results = list(tqdm(ex.map(design_point_safe, work, chunksize=1), total=len(work),
                                desc="design points", unit="pt", disable=not progress))
    else:
        results = [design_point_safe(w) for w in tqdm(work, desc="design points", unit="pt",
                                                      disable=not progress)]
    t2 = time.perf_counter()
    designs = [r for r in results if isinstance(r, PointDesign)]
    skipped += [SkippedPoint(p, f"design failed: {why}") for p, why in
                (r for r in results if not isinstance(r, PointDesign))]
    meta = {"package": "f16_design", "version": f16_design.__version__,
            "grid_config": Path(grid_path).name, "design_config": Path(design_path).name,
            "law": "EMF longitudinal Nz command law, see f16_design.controller",
            "measurements": ["vt_mps", "alpha_rad", "q_rps", "theta_rad", "nz_g"],
            "filter_realisation": "scipy.signal.tf2ss (controllable canonical)",
            "model_settings": _settings_record(cfg)}
    schedule = build_schedule(grid, designs, cfg, meta)
    cells = cell_centre_checks(schedule, cfg, trim_alpha_max_deg=grid.trim_alpha_max_deg)
    return DesignRun(grid, cfg, designs, skipped, schedule, cells, time.perf_counter() - t0, t2 - t1)


def _settings_record(cfg: DesignConfig) -> dict:
    a = cfg.analysis
    return {"delay_s": cfg.delay_s, "filter_pole_ratio": cfg.filter_pole_ratio,
            "speed_term_g_per_mps": cfg.speed_term_g_per_mps, "error_max_g": cfg.error_max_g,
            "elevator_max_rad": round(cfg.elevator_max_rad, 9), "lp_crossover_rad_s": cfg.lp_crossover_rad_s,
            "generator_slow_zeta_min": cfg.generator_slow_zeta_min,
            "actuator_bandwidth_rad_s": a.actuator_bandwidth_rad_s, "pade_order": a.pade_order,
            "sensors": {n: {"kind": s.kind, "bandwidth_rad_s": s.bandwidth_rad_s, "zeta": s.zeta}
                        for n, s in a.sensors.items()}}

