"""The whole offline design: grid -> point designs (parallel) -> schedule -> cell checks."""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass
from pathlib import Path

from f16_fcs.schedule import GENERATOR_OUTPUTS, MEASUREMENTS, GainSchedule
from f16_plant.parallel import process_pool as _pool
from tqdm import tqdm

import f16_design
from f16_design.config import DEFAULT_DESIGN, DesignConfig, load_design_config
from f16_design.design import PointDesign, break_partners, common_candidate, design_point_safe, evaluate_safe
from f16_design.grid import DEFAULT_GRID, DesignGrid, SkippedPoint, load_grid, trim_grid
from f16_design.schedule_build import CellCheck, ScheduleBuildError, build_schedule, cell_centre_checks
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
    partners = break_partners(trimmed, skipped, grid, cfg.tuning)
    t1 = time.perf_counter()
    with _pool(jobs) if jobs > 1 else contextlib.nullcontext() as ex:
        def pmap(fn, work, desc):
            it = ex.map(fn, work, chunksize=1) if ex else map(fn, work)
            return list(tqdm(it, total=len(work), desc=desc, unit="pt", disable=not progress))

        evals = pmap(evaluate_safe, [(t.point, cfg, partners.get(t.point)) for t in trimmed],
                     "tuning candidates")
        ok = [(t, e) for t, e in zip(trimmed, evals) if not isinstance(e, str)]
        skipped += [SkippedPoint(t.point, f"design failed: {e}") for t, e in zip(trimmed, evals)
                    if isinstance(e, str)]
        plain = [e for t, e in ok if t.point not in partners]    # the break partners' nodes are special
        common = common_candidate(plain or [e for _, e in ok], cfg.tuning.cap_preferred) if ok else None
        results = pmap(design_point_safe, [(t.point, cfg, e, common, partners.get(t.point)) for t, e in ok],
                       "design points")
    t2 = time.perf_counter()
    designs = [r for r in results if isinstance(r, PointDesign)]
    skipped += [SkippedPoint(p, f"design failed: {why}") for p, why in
                (r for r in results if not isinstance(r, PointDesign))]
    meta = {"package": "f16_design", "version": f16_design.__version__,
            "grid_config": Path(grid_path).name, "design_config": Path(design_path).name,
            "law": "EMF longitudinal Nz command law, see f16_design.controller",
            "measurements": list(MEASUREMENTS), "generator_outputs": list(GENERATOR_OUTPUTS),
            "filter_realisation": "scipy.signal.tf2ss (controllable canonical)",
            "model_settings": _settings_record(cfg),
            "common_candidate": vars(common) if common else None}
    try:
        schedule = build_schedule(grid, designs, cfg, meta)
    except ScheduleBuildError as e:
        failed = [s for s in skipped if s.reason.startswith("design failed")]
        first = f"; first: {failed[0].point}: {failed[0].reason[:160]}" if failed else ""
        raise ScheduleBuildError(f"{e} ({len(designs)} of {len(designs) + len(skipped)} grid nodes "
                                 f"designed: {len(skipped) - len(failed)} do not trim at 1 g within the "
                                 f"grid's alpha limit, {len(failed)} failed their design{first})") from None
    # cell centres are checked inside the flight envelope (the clearance's 1-g trim alpha limit);
    # the grid's own limit may be higher so that nodes just beyond the envelope are designed
    envelope = cfg.clearance.trim_alpha_max_deg if cfg.clearance else grid.trim_alpha_max_deg
    cells = cell_centre_checks(schedule, cfg, trim_alpha_max_deg=min(envelope, grid.trim_alpha_max_deg))
    return DesignRun(grid, cfg, designs, skipped, schedule, cells, time.perf_counter() - t0, t2 - t1)


def _settings_record(cfg: DesignConfig) -> dict:
    a = cfg.analysis
    return {"delay_s": cfg.delay_s, "filter_pole_ratio": cfg.filter_pole_ratio,
            "speed_term_g_per_mps": cfg.speed_term_g_per_mps, "error_max_g": cfg.error_max_g,
            "elevator_max_rad": round(cfg.elevator_max_rad, 9), "lp_crossover_rad_s": cfg.lp_crossover_rad_s,
            "generator_slow_zeta_min": cfg.generator_slow_zeta_min,
            "generator_slow_decay_min_per_s": cfg.generator_slow_decay_min_per_s,
            "actuator_bandwidth_rad_s": a.actuator_bandwidth_rad_s, "pade_order": a.pade_order,
            "sensors": {n: {"kind": s.kind, "bandwidth_rad_s": s.bandwidth_rad_s, "zeta": s.zeta}
                        for n, s in a.sensors.items()}}

