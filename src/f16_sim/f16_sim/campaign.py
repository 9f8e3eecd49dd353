"""Clearance and Monte Carlo campaigns (issue 14): scenarios x dispersed flight conditions and
model dispersions, flown by the offline runner as tasks on Dask, one Parquet row per run, plus a
worst-case search (GARTEUR FM-AG11 practice: optimisation over the same space, maximising a
criterion's violation).

A campaign file (YAML, ``CampaignFile``)::

    schema_version: 1
    name, description
    seed: 2026                     # every draw and every sensor seed derive from it
    samples: 500                   # draws of the space; runs = samples x scenarios
    sampling: lhs                  # monte_carlo | lhs | grid (samples levels per dimension)
    scenarios: [campaign_step_turn, ...]     # shipped names or files (relative to the campaign)
    flight: {altitude_m: DIST, mach: DIST, xcg: DIST, weight_factor: DIST}   # replace initial
    dispersions: {cm_q: DIST, ...}           # f16_plant.uncertainty.TERMS
    trim_alpha_max_deg: 15         # a draw trimming above this is outside the envelope
    worst_case: {criterion, scenario, maxiter, popsize, seed}   # optional
    DIST: {dist: uniform, low, high} | {dist: normal, mean, sd} | {dist: truncnorm, mean, sd, low, high}

The pseudo-scenario ``linear`` in ``scenarios`` adds, per draw, the linear criteria of the flown
schedule on the dispersed aircraft (``f16_design.dispersed``: exact-delay margins at every
break, disk margin, closed-loop eigenvalues, short-period damping and CAP). Each run is a pure
function of (scenario, draw, seed) (``fly_run``): re-running one row gives it bit for bit.
Criteria (``CRITERIA``, each "value <= limit"): alpha at most 2 deg over the AoA limit; Nz at
most the g limit; |beta| <= 5 deg (no departure); no aborted flight (envelope limit); overshoot
<= 15 % and |error| <= 0.02 g 5 s after each Nz step held 5 s or more; |Nz - command| <= 0.05 g
from 3 to 5 s after each release (when no new command comes in those 5 s); the estimated AoA
within 2 deg of the truth after a vane fault (when the scenario flies the estimator); no
failsafe frame. A criterion that does not apply to a run is empty (null), not passed.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

import numpy as np
from f16_design.dispersed import LINEAR_CRITERIA
from f16_plant.loading import InputError, Strict, check, read_yaml
from f16_plant.uncertainty import TERMS, Distribution, Space, space
from pydantic import Field, field_validator

from f16_sim.sweep import CRITERIA as SWEEP_CRITERIA

CAMPAIGN_DIR = Path(__file__).resolve().parent / "campaigns"
FLIGHT_BOUNDS = {"altitude_m": (0.0, 15240.0), "mach": (0.1, 0.6), "xcg": (0.2, 0.45),
                 "weight_factor": (0.8, 1.3)}
ISSUE_11 = {k: lim for k, (lim, _, _) in SWEEP_CRITERIA.items()}   # the law's requirements, one place
CRITERIA: dict[str, tuple[float, str, str]] = {   # name -> (limit, unit, what)
    "alpha_excess_deg": (ISSUE_11["alpha_excess_deg"], "deg", "alpha above the AoA limit"),
    "nz_excess_g": (0.0, "g", "Nz above the g limit"),
    "beta_max_deg": (ISSUE_11["beta_max_deg"], "deg", "largest |sideslip| (departure)"),
    "aborted": (0.0, "1", "flight stopped at an envelope limit"),
    "overshoot_pct": (ISSUE_11["overshoot_pct"], "%", "largest overshoot of an Nz step"),
    "error_5s_g": (ISSUE_11["error_5s_g"], "g", "largest |error| 5 s after an Nz step"),
    "release_error_g": (ISSUE_11["release_error_g"], "g", "largest |Nz - command| 3-5 s after a release"),
    "aoa_error_deg": (2.0, "deg", "largest |estimated AoA - true AoA| after a vane fault"),
    "failsafe_frames": (0.0, "frames", "frames in failsafe hold"),
    # the linear criteria of the flown schedule on the dispersed aircraft (the pseudo-scenario
    # ``linear``, f16_design.dispersed): each group's worst deficit against its requirement
    **{k: (0.0, unit, f"deficit: {what}") for k, (unit, what) in LINEAR_CRITERIA.items()},
}
LINEAR = "linear"              # the pseudo-scenario of the linear criteria (no flight)
FLIGHT_CRITERIA = tuple(k for k in CRITERIA if k not in LINEAR_CRITERIA)


class WorstCaseModel(Strict):
    criterion: str
    scenario: str
    maxiter: int = Field(default=4, ge=1, le=200)
    popsize: int = Field(default=16, ge=5, le=500)     # total population (scipy's is per dimension)
    seed: int = Field(default=0, ge=0)


class CampaignFile(Strict):
    schema_version: Literal[1]
    name: str = Field(min_length=1, pattern=r"^[\w.-]+$")
    description: str = ""
    seed: int = Field(ge=0, le=2**31 - 1)
    samples: int = Field(ge=1, le=1_000_000)
    sampling: Literal["monte_carlo", "lhs", "grid"] = "lhs"
    scenarios: list[str] = Field(min_length=1)
    duration_s: float | None = Field(default=None, gt=0.0, le=3600.0)
    flight: dict[str, Distribution] = Field(default_factory=dict)
    dispersions: dict[str, Distribution] = Field(default_factory=dict)
    trim_alpha_max_deg: float = Field(default=15.0, gt=0.0, le=30.0)
    worst_case: list[WorstCaseModel] = Field(default_factory=list)

    @field_validator("worst_case", mode="before")
    @classmethod
    def _one_or_more(cls, v):
        """One search (a mapping) or a list of them."""
        return [v] if isinstance(v, dict) else v


@dataclass(frozen=True)
class Campaign:
    name: str
    description: str
    seed: int
    samples: int
    sampling: str
    scenarios: tuple[str, ...]            # resolved scenario paths
    duration_s: float | None
    space: Space
    trim_alpha_max_deg: float
    worst_case: tuple[WorstCaseModel, ...]
    source: str

    @property
    def params(self) -> tuple[str, ...]:
        return tuple(self.space.dists)

    def draws(self) -> list[dict[str, float]]:
        return self.space.sample(self.samples, self.seed, self.sampling)

    def runs(self) -> list[dict]:
        """Every run: id, scenario, draw index, its parameters and its sensor seed."""
        out = []
        for j, d in enumerate(self.draws()):
            for k, sc in enumerate(self.scenarios):
                rid = j * len(self.scenarios) + k
                out.append({"run_id": rid, "scenario": sc, "draw": j, "params": d,
                            "sensor_seed": int(np.random.default_rng([self.seed, rid]).integers(2**31 - 1))})
        return out


def load_campaign(path: str | Path) -> Campaign:
    """The campaign file (``CampaignFile``); InputError naming the file and the key otherwise."""
    from f16_sim.scenario import SCENARIO_DIR

    p = Path(path)
    if not p.suffix and not p.exists():
        p = CAMPAIGN_DIR / f"{path}.yaml"
    m = check(CampaignFile, read_yaml(p, "campaign file"), str(p))
    scen = []
    for s in m.scenarios:
        if s == LINEAR:
            if not {"altitude_m", "mach"} <= set(m.flight):
                raise InputError(f"{p}: the '{LINEAR}' scenario needs flight dispersions of altitude_m "
                                 "and mach")
            scen.append(LINEAR)
            continue
        cand = [p.parent / s, SCENARIO_DIR / f"{s}.yaml", Path(s)]
        hit = next((c for c in cand if c.is_file()), None)
        if hit is None:
            raise InputError(f"{p}: scenario {s!r} is neither a shipped scenario nor a file")
        scen.append(str(hit.resolve()))
    for k in m.flight:
        if k not in FLIGHT_BOUNDS:
            raise InputError(f"{p}: unknown flight dispersion {k!r}; known: {', '.join(FLIGHT_BOUNDS)}")
    for k in m.dispersions:
        if k not in TERMS:
            raise InputError(f"{p}: unknown dispersion {k!r}; known: {', '.join(TERMS)}")
    sp = space({**m.flight, **m.dispersions}, FLIGHT_BOUNDS, source=str(p))
    for i, w in enumerate(m.worst_case):
        if w.criterion not in CRITERIA:
            raise InputError(f"{p}: worst_case[{i}].criterion {w.criterion!r}; known: {', '.join(CRITERIA)}")
        if not any(Path(s).stem == w.scenario for s in scen):
            raise InputError(f"{p}: worst_case[{i}].scenario {w.scenario!r} is not one of the scenarios")
        if w.criterion.startswith("lin_") != (w.scenario == LINEAR):
            raise InputError(f"{p}: worst_case[{i}]: a linear criterion (lin_*) is searched on the "
                             f"'{LINEAR}' scenario, a nonlinear one on a flight")
    return Campaign(m.name, m.description, m.seed, m.samples, m.sampling, tuple(scen), m.duration_s, sp,
                    m.trim_alpha_max_deg, tuple(m.worst_case), str(p))


# -- one run ----------------------------------------------------------------------------------
def dispersed_scenario(scenario_path: str, params: dict[str, float], sensor_seed: int,
                       duration_s: float | None = None):
    """The scenario with the draw applied: flight condition into ``initial`` (Mach -> airspeed
    at the altitude), model terms into ``uncertainty``, the run's sensor seed."""
    from f16_plant.atmosphere import isa1976

    from f16_sim.scenario import load_scenario

    sc = load_scenario(scenario_path)
    alt = params.get("altitude_m", sc.altitude_m)
    v = params["mach"] * float(isa1976(alt)[3]) if "mach" in params else sc.airspeed_mps
    return replace(sc, altitude_m=alt, airspeed_mps=v, xcg=params.get("xcg", sc.xcg),
                   weight_factor=params.get("weight_factor", sc.weight_factor), seed=sensor_seed,
                   duration_s=duration_s or sc.duration_s,
                   uncertainty={k: x for k, x in params.items() if k in TERMS})


def criteria_of(r, alpha_limit_deg: float, nz_limit_g: float) -> dict[str, float]:
    """The flight criteria's values of one flight (``FLIGHT_CRITERIA``; NaN where one does not
    apply)."""
    from f16_sim.metrics import level_reading_g, step_metrics

    t, nz, cmd = r["t_s"], r["nz_g"], level_reading_g(r) + r["nz_cmd_limited_g"]
    out = dict.fromkeys(FLIGHT_CRITERIA, math.nan)
    out["aborted"] = float(bool(r.aborted))
    if len(t) < 2:
        return out
    out["alpha_excess_deg"] = math.degrees(float(np.max(r["alpha_rad"]))) - alpha_limit_deg
    out["nz_excess_g"] = float(np.max(nz)) - nz_limit_g
    out["beta_max_deg"] = math.degrees(float(np.max(np.abs(r["beta_rad"]))))
    out["failsafe_frames"] = float(np.nansum(r["failsafe"]))
    ov, err, rel = [], [], []
    for s in r.scenario.segments:
        if s.channel != "nz_cmd_g" or s.kind not in ("step", "pulse"):
            continue
        held = math.inf if s.kind == "step" else s.duration_s
        if held >= 5.0 and s.start_s + 5.05 <= t[-1]:
            m = step_metrics(r, s.start_s, s.amplitude)
            ov.append(m["overshoot_pct"])
            err.append(abs(m["error_at_5s_g"]))
        end = s.start_s + held
        k = (t >= end + 3.0) & (t < end + 5.0)
        after = (t > end) & (t < end + 5.0)
        if np.any(k) and np.ptp(r["nz_cmd_g"][after]) == 0.0:     # no new command in the 5 s
            rel.append(float(np.max(np.abs(nz[k] - cmd[k]))))
    for name, vals in (("overshoot_pct", ov), ("error_5s_g", err), ("release_error_g", rel)):
        if vals:
            out[name] = float(max(vals))
    vane = [f for f in r.scenario.faults if f.channel == "alpha_rad"]
    if vane and r.scenario.estimator is not None:
        k = t >= min(f.start_s for f in vane)
        out["aoa_error_deg"] = math.degrees(float(np.max(np.abs(r["alpha_hat_rad"][k] - r["alpha_rad"][k]))))
    return out


@functools.cache
def _shipped_schedule():
    """The shipped gain schedule, read once per worker process (0.6 s a read)."""
    from f16_fcs.schedule import load_schedule

    return load_schedule()


def fly_run(run: dict, duration_s: float | None = None, trim_alpha_max_deg: float = 15.0) -> dict:
    """Fly one run (``Campaign.runs``): its row of inputs, criteria, pass / fail and status
    ("ok", "outside: ..." when the draw does not trim inside the envelope). Pure: the same run
    gives the same row (wall time aside)."""
    import logging

    from f16_fcs.fcs import load_fcs_config
    from f16_plant.threads import limit_math_threads
    from f16_plant.trim import TrimError

    from f16_sim.runner import run as fly

    limit_math_threads()
    logging.getLogger("f16_fcs").setLevel(logging.ERROR)
    row = {"run_id": run["run_id"], "scenario": Path(run["scenario"]).stem, "draw": run["draw"],
           "sensor_seed": run["sensor_seed"], **{f"p_{k}": v for k, v in run["params"].items()}}
    t0 = time.perf_counter()
    if run["scenario"] == LINEAR:
        return row | _linear_row(run["params"], trim_alpha_max_deg) | {"wall_s": time.perf_counter() - t0}
    sc = dispersed_scenario(run["scenario"], run["params"], run["sensor_seed"], duration_s)
    try:
        r = fly(sc, _shipped_schedule())
    except (TrimError, ValueError) as e:
        return row | {"status": f"outside: {str(e).splitlines()[0]}", "wall_s": time.perf_counter() - t0}
    alpha_trim = math.degrees(r.trim["alpha_rad"])
    if alpha_trim > trim_alpha_max_deg:
        return row | {"status": f"outside: 1-g trim alpha {alpha_trim:.1f} deg",
                      "wall_s": time.perf_counter() - t0}
    prot = load_fcs_config().protection
    vals = criteria_of(r, math.degrees(prot.alpha_limit_rad), prot.nz_max_g)
    row |= {"status": "ok", "wall_s": time.perf_counter() - t0, "trim_alpha_deg": alpha_trim}
    return row | judged(vals)


def judged(vals: dict[str, float]) -> dict:
    """Criterion values with their pass flags and the run's overall pass: a criterion that does
    not apply (NaN) is null, neither passed nor failed."""
    out = {}
    for k, v in vals.items():
        ok = not math.isnan(v)
        out[k], out[f"pass_{k}"] = (float(v), bool(v <= CRITERIA[k][0])) if ok else (None, None)
    out["pass"] = all(out[f"pass_{k}"] is not False for k in vals)
    return out


def _linear_row(params: dict[str, float], trim_alpha_max_deg: float) -> dict:
    """The linear criteria at the draw (``f16_design.dispersed``); "outside" when the dispersed
    aircraft does not trim there or trims above ``trim_alpha_max_deg``."""
    from f16_design.dispersed import linear_criteria
    from f16_plant.atmosphere import isa1976

    from f16_plant import nominal, trim, uncertainty

    h, m = params["altitude_m"], params["mach"]
    xcg, w = params.get("xcg", 0.30), params.get("weight_factor", 1.0)
    disp = {k: v for k, v in params.items() if k in TERMS}
    try:
        p = uncertainty.apply(nominal().with_weight_factor(w).with_xcg(xcg), disp)
        alpha = math.degrees(trim(p, altitude_m=h, airspeed_mps=m * float(isa1976(h)[3])).alpha_rad)
        if alpha > trim_alpha_max_deg:
            return {"status": f"outside: 1-g trim alpha {alpha:.1f} deg", "trim_alpha_deg": alpha}
        vals = linear_criteria(h, m, xcg, w, disp, None)
    except ValueError as e:
        return {"status": f"outside: {str(e).splitlines()[0]}"}
    return {"status": "ok", "trim_alpha_deg": alpha} | judged(vals)


def columns(c: Campaign) -> list[tuple[str, str]]:
    """The Parquet schema of a campaign's rows: (name, arrow type)."""
    cols = [("run_id", "int64"), ("scenario", "string"), ("draw", "int64"), ("sensor_seed", "int64")]
    cols += [(f"p_{k}", "float64") for k in c.params]
    cols += [("status", "string"), ("wall_s", "float64"), ("trim_alpha_deg", "float64")]
    cols += [(k, "float64") for k in CRITERIA] + [(f"pass_{k}", "bool_") for k in CRITERIA]
    cols += [("pass", "bool_")]
    return cols


# -- the table (Parquet parts, resumable) ------------------------------------------------------
class RunTable:
    """The campaign's rows as Parquet parts in ``out/runs/`` (``part-NNNNN.parquet``), written as
    results arrive; a campaign restarted on the same directory flies only the missing rows."""

    def __init__(self, out: Path, c: Campaign, flush_every: int = 25):
        import pyarrow as pa

        self.dir = Path(out) / "runs"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.schema = pa.schema([(n, getattr(pa, t)()) for n, t in columns(c)])
        self.flush_every, self.pending = flush_every, []
        self.n_parts = len(list(self.dir.glob("part-*.parquet")))

    def done(self) -> set[int]:
        t = self.read()
        return set() if t is None else set(t.column("run_id").to_pylist())

    def read(self):
        import pyarrow as pa
        import pyarrow.parquet as pq

        parts = sorted(self.dir.glob("part-*.parquet"))
        if not parts:
            return None
        t = pa.concat_tables([pq.read_table(p, schema=self.schema) for p in parts])
        return t.sort_by("run_id")

    def add(self, row: dict) -> None:
        self.pending.append(row)
        if len(self.pending) >= self.flush_every:
            self.flush()

    def flush(self) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        if not self.pending:
            return
        t = pa.Table.from_pylist([{n: r.get(n) for n in self.schema.names} for r in self.pending],
                                 schema=self.schema)
        tmp = self.dir / f".part-{self.n_parts:05d}.tmp"
        pq.write_table(t, tmp)
        tmp.rename(self.dir / f"part-{self.n_parts:05d}.parquet")    # a part is whole or absent
        self.n_parts += 1
        self.pending = []


# -- Dask ---------------------------------------------------------------------------------------
def local_cluster(workers: int | None = None):
    """A LocalCluster on this machine: one single-threaded worker process per core (BLAS limited
    to one thread in each), on the loopback interface, no dashboard."""
    import os

    import dask
    from dask.distributed import LocalCluster
    from f16_plant.threads import THREAD_ENV

    n = workers or max(1, len(os.sched_getaffinity(0)))
    dask.config.set({"distributed.nanny.pre-spawn-environ": dict(THREAD_ENV),
                     "distributed.worker.daemon": False})
    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                        dashboard_address=None, silence_logs=40)


def run_campaign(c: Campaign, out: Path, client, *, progress: bool = True, on_result=None,
                 retries: int = 3) -> dict:
    """Fly every run of ``c`` not already in ``out``'s table, as Dask tasks on ``client`` (a
    killed worker's tasks are retried elsewhere, up to ``retries`` times); rows stream to
    Parquet. ``on_result(n_done)`` is called after each row (tests). Returns counts."""
    from dask.distributed import as_completed
    from tqdm import tqdm

    table = RunTable(out, c)
    done = table.done()                          # read the finished parts once
    todo = [r for r in c.runs() if r["run_id"] not in done]
    total = c.samples * len(c.scenarios)
    futures = [client.submit(fly_run, r, c.duration_s, c.trim_alpha_max_deg, retries=retries, pure=False,
                             key=f"{c.name}-run-{r['run_id']}") for r in todo]
    bar = tqdm(total=total, initial=total - len(todo), desc=f"campaign {c.name}", unit="flight",
               disable=not progress)
    n = 0
    try:
        for fut in as_completed(futures):
            table.add(fut.result())
            fut.release()
            n += 1
            bar.update(1)
            if on_result is not None:
                on_result(n)
    finally:
        table.flush()
        bar.close()
    return {"total": total, "flown": n, "resumed": total - len(todo)}


OUTSIDE_SCORE = -1e9
# -- worst-case search -----------------------------------------------------------------------
def search_bounds(sp: Space) -> list[tuple[float, float]]:
    """The search box of each parameter: a uniform's or truncated normal's range, a normal's
    mean +- 3 sd, each inside the parameter's allowed range."""
    out = []
    for k, d in sp.dists.items():
        lo, hi = sp.bounds[k]
        a, b = (d.mean - 3 * d.sd, d.mean + 3 * d.sd) if d.dist == "normal" else (d.low, d.high)
        out.append((max(a, lo), min(b, hi)))
    return out


def worst_case_search(objective, bounds, *, maxiter: int, popsize: int, seed: int, mapper=map) -> tuple:
    """Maximise ``objective(x)`` over the box ``bounds`` with ``scipy.optimize.differential_evolution``
    (``popsize`` members in all, evaluated a generation at a time through ``mapper``, e.g. a Dask
    client's map); returns (x, value, evaluations)."""
    from scipy.optimize import differential_evolution

    def neg(x):
        return -objective(x)

    def workers(f, xs):
        return list(mapper(f, list(xs)))

    per_dim = max(1, math.ceil(popsize / len(bounds)))
    res = differential_evolution(neg, bounds, maxiter=maxiter, popsize=per_dim, seed=seed, polish=False,
                                 updating="deferred", workers=workers, tol=0.0, init="latinhypercube")
    return res.x, -res.fun, res.nfev


def _violation(x, c_params, scenario, criterion, duration_s, trim_alpha_max_deg):
    """The worst-case objective: the criterion's value minus its limit (> 0: violated) at the
    parameters ``x``; a draw outside the envelope, or where the criterion does not apply, scores
    ``OUTSIDE_SCORE`` (never the worst case; finite, as differential evolution needs)."""
    params = dict(zip(c_params, map(float, x)))
    row = fly_run({"run_id": -1, "scenario": scenario, "draw": -1, "params": params, "sensor_seed": 0},
                  duration_s, trim_alpha_max_deg)
    v = row.get(criterion, math.nan)
    ok = row["status"] == "ok" and v is not None and not math.isnan(v)
    return v - CRITERIA[criterion][0] if ok else OUTSIDE_SCORE


def run_worst_cases(c: Campaign, client, out: Path) -> list[dict]:
    """Every worst-case search of the campaign, in its order (``run_worst_case``)."""
    return [run_worst_case(c, w, client, out) for w in c.worst_case]


def run_worst_case(c: Campaign, w: WorstCaseModel, client, out: Path) -> dict:
    """One worst-case search on ``client``; writes the worst case as a scenario file
    (``out``/worst_case_<criterion>.yaml) that ``f16-scenario`` and ``f16-sil`` fly unchanged
    (a linear criterion's worst point with the campaign's first flight)."""
    import functools

    import yaml

    scenario = next(s for s in c.scenarios if Path(s).stem == w.scenario)
    f = functools.partial(_violation, c_params=c.params, scenario=scenario, criterion=w.criterion,
                          duration_s=c.duration_s, trim_alpha_max_deg=c.trim_alpha_max_deg)

    def mapper(fn, xs):
        return client.gather(client.map(fn, xs, pure=False))

    x, v, nfev = worst_case_search(f, search_bounds(c.space), maxiter=w.maxiter, popsize=w.popsize,
                                   seed=w.seed, mapper=mapper)
    params = dict(zip(c.params, map(float, x)))
    if v <= OUTSIDE_SCORE:
        v = math.nan                                   # the criterion applied at no searched draw
    if scenario == LINEAR:          # the file flies the worst point with the campaign's first flight
        from f16_sim.scenario import SCENARIO_DIR

        scenario = next((s for s in c.scenarios if s != LINEAR),
                        str(SCENARIO_DIR / "nz_step_15kft_500fps.yaml"))
    sc = dispersed_scenario(scenario, params, 0, c.duration_s)
    d = yaml.safe_load(Path(scenario).read_text())
    d["name"] = f"worst_{c.name}_{w.criterion}"
    d["description"] = (f"worst case of campaign {c.name} for {w.criterion}: violation {v:+.4g} "
                        f"{CRITERIA[w.criterion][1]} ({nfev} flights searched)")
    d["initial"] = d.get("initial", {}) | {"altitude_m": sc.altitude_m, "airspeed_mps": sc.airspeed_mps,
                                           "xcg": sc.xcg, "weight_factor": sc.weight_factor}
    d["duration_s"] = sc.duration_s
    for block in ("inputs", "faults"):            # what the campaign's duration cuts off
        if block in d:
            d[block] = [x for x in d[block] if x["start_s"] < sc.duration_s]
    d["sensors"] = d.get("sensors", {}) | {"seed": 0}
    if sc.uncertainty:
        d["uncertainty"] = dict(sc.uncertainty)
    path = Path(out) / f"worst_case_{w.criterion}.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    return {"criterion": w.criterion, "violation": v, "params": params, "evaluations": nfev,
            "scenario": str(path)}
