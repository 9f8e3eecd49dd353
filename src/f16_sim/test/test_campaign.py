"""Campaigns on Dask (issue 14): the campaign file is strict, a row is a pure function of its
run, the worst-case search finds a known maximum, a killed worker loses and duplicates no row,
an interrupted campaign resumes without redoing rows, an external scheduler runs it unchanged."""

from __future__ import annotations

import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from f16_plant.loading import InputError
from f16_sim.campaign import (
    CRITERIA,
    FLIGHT_CRITERIA,
    RunTable,
    fly_run,
    load_campaign,
    local_cluster,
    run_campaign,
    worst_case_search,
)

SMALL = {"schema_version": 1, "name": "small", "seed": 5, "samples": 6, "sampling": "lhs", "duration_s": 4.0,
         "scenarios": ["campaign_step_pull"],
         "flight": {"altitude_m": {"dist": "uniform", "low": 3000.0, "high": 6000.0},
                    "mach": {"dist": "uniform", "low": 0.4, "high": 0.6}},
         "dispersions": {"cm_q": {"dist": "uniform", "low": 0.8, "high": 1.2},
                         "cz": {"dist": "normal", "mean": 1.0, "sd": 0.05}}}


def campaign_file(tmp_path: Path, **changes) -> Path:
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(SMALL | changes))
    return p


def rows_of(out: Path, c) -> list[dict]:
    t = RunTable(out, c).read()
    return [] if t is None else t.to_pylist()


def same_row(a: dict, b: dict) -> bool:
    """Equal rows (wall time aside); a column a row does not have is null in the table."""
    keys = (set(a) | set(b)) - {"wall_s"}
    return all(a.get(k) == b.get(k) for k in keys)


@pytest.mark.parametrize("change, says", [
    ({"sampels": 3}, "unknown key 'sampels'"),
    ({"flight": {"altitude": {"dist": "uniform", "low": 1.0, "high": 2.0}}},
     "unknown flight dispersion 'altitude'"),
    ({"dispersions": {"cmq": {"dist": "uniform", "low": 0.9, "high": 1.1}}},
     "unknown dispersion 'cmq'"),
    ({"dispersions": {"cm_q": {"dist": "uniform", "low": 0.9, "hgh": 1.1}}},
     "unknown key 'dispersions.cm_q.uniform.hgh'"),
    ({"scenarios": ["no_such_scenario"]}, "scenario 'no_such_scenario' is neither"),
    ({"sampling": "sobol"}, "'sampling' = 'sobol'"),
    ({"worst_case": {"criterion": "speed", "scenario": "campaign_step_pull"}},
     "worst_case[0].criterion 'speed'"),
    ({"worst_case": {"criterion": "lin_cap", "scenario": "campaign_step_pull"}},
     "a linear criterion (lin_*) is searched on the 'linear' scenario"),
    ({"scenarios": ["linear"], "flight": {"xcg": {"dist": "uniform", "low": 0.25, "high": 0.3}}},
     "the 'linear' scenario needs flight dispersions of altitude_m and mach"),
])
def test_a_bad_campaign_file_is_refused_by_name(tmp_path, change, says):
    p = campaign_file(tmp_path, **change)
    with pytest.raises(InputError, match=f"^{re.escape(str(p))}: .*{re.escape(says)}"):
        load_campaign(p)


def test_a_row_is_a_pure_function_of_its_run(tmp_path):
    c = load_campaign(campaign_file(tmp_path))
    run = c.runs()[3]
    a, b = fly_run(run, c.duration_s), fly_run(run, c.duration_s)
    assert a["status"] == "ok" and same_row(a, b)
    assert c.runs() == load_campaign(campaign_file(tmp_path)).runs()          # the draws, by seed
    assert c.runs() != load_campaign(campaign_file(tmp_path, seed=6)).runs()
    for k in FLIGHT_CRITERIA:
        assert a[f"pass_{k}"] is (None if a[k] is None else a[k] <= CRITERIA[k][0])


def test_the_worst_case_search_finds_a_known_maximum():
    """Differential evolution through a map (the Dask client's in a campaign): the maximum of a
    smooth function with one peak at (0.3, -0.2) in the box [-1, 1]^2, value 1."""
    def f(x):
        return 1.0 - (x[0] - 0.3) ** 2 - (x[1] + 0.2) ** 2

    calls = []

    def mapper(fn, xs):
        calls.append(len(xs))
        return map(fn, xs)

    x, v, nfev = worst_case_search(f, [(-1.0, 1.0), (-1.0, 1.0)], maxiter=60, popsize=20, seed=3,
                                   mapper=mapper)
    assert v == pytest.approx(1.0, abs=1e-4)
    assert x == pytest.approx([0.3, -0.2], abs=1e-2)
    assert sum(calls) == nfev and max(calls) == 20          # a whole generation per map call


@pytest.fixture(scope="module")
def cluster():
    from dask.distributed import Client

    with local_cluster(2) as cl, Client(cl) as client:
        yield cl, client


@pytest.mark.slow
def test_a_killed_worker_loses_and_duplicates_no_row(tmp_path, cluster):
    """Issue 14 (item 3): a 2-worker LocalCluster; one worker process is killed (SIGKILL) after the
    third row; its tasks are retried on the other worker (or on the nanny's restart) and the
    table has every run exactly once, each equal to the run flown alone."""
    cl, client = cluster
    c = load_campaign(campaign_file(tmp_path, samples=8))
    pids = client.run(os.getpid)
    killed = []

    def kill_one(n):
        if n == 3 and not killed:
            addr, pid = sorted(pids.items())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(addr)

    counts = run_campaign(c, tmp_path / "out", client, progress=False, on_result=kill_one)
    assert killed and counts["flown"] == 8
    rows = rows_of(tmp_path / "out", c)
    assert sorted(r["run_id"] for r in rows) == list(range(8))
    alone = {r["run_id"]: fly_run(r, c.duration_s) for r in c.runs()[:3]}
    for r in rows[:3]:
        assert same_row(r, alone[r["run_id"]])
    client.wait_for_workers(2, timeout=60)


@pytest.mark.slow
def test_an_interrupted_campaign_resumes_where_it_stopped(tmp_path, cluster):
    _, client = cluster
    c = load_campaign(campaign_file(tmp_path, samples=6))
    out = tmp_path / "out"

    def stop(n):
        if n == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(c, out, client, progress=False, on_result=stop)
    first = rows_of(out, c)
    assert len(first) == 2                             # what finished before the stop is kept
    counts = run_campaign(c, out, client, progress=False)
    assert counts == {"total": 6, "flown": 4, "resumed": 2}
    rows = rows_of(out, c)
    assert sorted(r["run_id"] for r in rows) == list(range(6))
    again = run_campaign(c, out, client, progress=False)
    assert again["flown"] == 0 and len(rows_of(out, c)) == 6


def _dask_cli(*args, **kw):
    exe = Path(sys.executable).with_name("dask")
    return subprocess.Popen([str(exe), *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, **kw)


@pytest.mark.slow
def test_the_cli_runs_on_an_external_scheduler_with_two_workers(tmp_path):
    """Issue 14 (done-when): ``f16-campaign --scheduler`` on a scheduler and two workers started as
    separate processes (loopback only), the worst-case search and the report included; the
    worst case is a scenario file the runner flies unchanged."""
    from f16_plant.threads import THREAD_ENV

    env = os.environ | THREAD_ENV
    sched_file = tmp_path / "scheduler.json"
    procs = [_dask_cli("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                       "--scheduler-file", str(sched_file), env=env)]
    try:
        t0 = time.monotonic()
        while not sched_file.exists() and time.monotonic() - t0 < 60:
            time.sleep(0.2)
        procs += [_dask_cli("worker", "--scheduler-file", str(sched_file), "--nthreads", "1",
                            "--host", "127.0.0.1", "--no-dashboard", env=env) for _ in range(2)]
        address = json.loads(sched_file.read_text())["address"]
        from dask.distributed import Client

        with Client(address, timeout="60s") as c:         # both workers in before the CLI counts them
            c.wait_for_workers(2, timeout=120)
        p = campaign_file(tmp_path, duration_s=14.0, samples=4, worst_case={
            "criterion": "release_error_g", "scenario": "campaign_step_pull", "maxiter": 1, "popsize": 6,
            "seed": 1})
        out = tmp_path / "out"
        r = subprocess.run([sys.executable, "-m", "f16_sim.cli.campaign_cli", str(p), "--scheduler",
                            address, "--out", str(out), "--quiet"], capture_output=True, text=True,
                           timeout=600, env=env)
        assert r.returncode in (0, 1), r.stderr[-3000:]
        assert "4 runs (4 flights, 0 linear evaluations) on 2 Dask workers" in r.stdout, r.stdout
        assert len(rows_of(out, load_campaign(p))) == 4
        html = (out / "report.html").read_text()
        assert html.count("data:image/png;base64,") >= 3 and "Worst-case search" in html
        from f16_sim.runner import run
        from f16_sim.scenario import load_scenario

        worst = load_scenario(out / "worst_case_release_error_g.yaml")
        assert worst.uncertainty and run(worst).trim
    finally:
        for pr in procs:
            pr.terminate()
        for pr in procs:
            pr.wait(timeout=30)


def test_the_cli_refuses_bad_input_in_one_line(tmp_path):
    p = campaign_file(tmp_path, sampels=3)
    r = subprocess.run([sys.executable, "-m", "f16_sim.cli.campaign_cli", str(p)], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0 and "unknown key 'sampels'" in r.stderr
    h = subprocess.run([sys.executable, "-m", "f16_sim.cli.campaign_cli", "--help"], capture_output=True,
                       text=True)
    assert h.returncode == 0 and "--scheduler" in h.stdout


def test_the_report_counts_pass_rates_over_the_runs_a_criterion_applies_to(tmp_path):
    """``campaign_report.summary`` on a table of known rows: a criterion that does not apply to a
    run (null) is neither a pass nor a fail; runs outside the envelope count for no criterion;
    the worst run is the one with the largest value."""
    from f16_sim.campaign_report import summary

    c = load_campaign(campaign_file(tmp_path))
    table = RunTable(tmp_path / "out", c, flush_every=100)
    base = {"scenario": "campaign_step_pull", "draw": 0, "sensor_seed": 1, "p_altitude_m": 3000.0,
            "p_mach": 0.5, "p_cm_q": 1.0, "p_cz": 1.0, "status": "ok"}
    values = [0.01, 0.08, None, 0.03]
    for i, v in enumerate(values):
        table.add(base | {"run_id": i, "release_error_g": v,
                          "pass_release_error_g": None if v is None else v <= 0.05})
    table.add(base | {"run_id": 4, "status": "outside: no trim", "release_error_g": 9.0})
    table.flush()
    s = summary(table.read())
    rel = s["criteria"]["release_error_g"]
    assert (s["runs"], s["inside"], s["outside"]) == (5, 4, 1)
    assert (rel["applies"], rel["pass"]) == (3, 2)
    assert rel["worst"]["run_id"] == 1 and rel["worst"]["value"] == 0.08


@pytest.mark.slow
def test_the_linear_scenario_adds_the_linear_criteria_and_their_worst_case(tmp_path, cluster):
    """The pseudo-scenario ``linear``: per draw one row of the flown schedule's linear criteria
    on the dispersed aircraft (none of the flight criteria), the flights none of the linear
    ones; a worst-case search of a linear criterion writes a scenario file at its worst point
    (with the campaign's flight) that the runner flies."""
    from f16_sim.campaign import run_worst_cases
    from f16_sim.runner import run
    from f16_sim.scenario import load_scenario

    _, client = cluster
    c = load_campaign(campaign_file(tmp_path, scenarios=["linear", "campaign_step_pull"], samples=3,
                                    worst_case=[{"criterion": "lin_phase_margin", "scenario": "linear",
                                                 "maxiter": 1, "popsize": 5, "seed": 2}]))
    run_campaign(c, tmp_path / "out", client, progress=False)
    rows = rows_of(tmp_path / "out", c)
    lin = [r for r in rows if r["scenario"] == "linear" and r["status"] == "ok"]
    flights = [r for r in rows if r["scenario"] == "campaign_step_pull" and r["status"] == "ok"]
    assert len(lin) == 3 and len(flights) == 3
    for r in lin:
        assert all(r[k] is not None for k in CRITERIA if k.startswith("lin_"))
        assert r["alpha_excess_deg"] is None and r["pass_alpha_excess_deg"] is None
    for r in flights:
        assert all(r[k] is None for k in CRITERIA if k.startswith("lin_"))
    (w,) = run_worst_cases(c, client, tmp_path / "out")
    assert w["criterion"] == "lin_phase_margin" and math.isfinite(w["violation"])
    assert w["violation"] >= max(r["lin_phase_margin"] for r in lin) - 1e-9 or w["evaluations"] >= 5
    sc = load_scenario(w["scenario"])
    assert sc.uncertainty == {k: v for k, v in w["params"].items() if k in ("cm_q", "cz")}
    assert run(sc).trim


@pytest.mark.slow
def test_no_scheduler_at_the_address_is_one_line_and_exit_2(tmp_path):
    p = campaign_file(tmp_path)
    r = subprocess.run([sys.executable, "-m", "f16_sim.cli.campaign_cli", str(p), "--scheduler",
                        "tcp://127.0.0.1:1", "--out", str(tmp_path / "out"), "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "no Dask scheduler with a worker at tcp://127.0.0.1:1" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()          # nothing written for a campaign that did not fly
