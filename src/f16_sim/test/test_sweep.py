"""The nonlinear sweep (f16-sweep): points read from a clearance table, a manoeuvre's metrics
against the issue-11 criteria, the CLI's refusal of a missing table."""

import pytest
from f16_sim.cli.sweep_cli import main as sweep_main
from f16_sim.sweep import CRITERIA, SweepPoint, fly_point, points_from_clearance

PUBLISHED = SweepPoint(0, 4572.0, 0.4730, 0.30, 1.0)       # 15 000 ft / 500 ft/s


def test_points_are_the_inside_rows_of_the_clearance_table(tmp_path):
    p = tmp_path / "clearance.csv"
    p.write_text("index,altitude_m,mach,xcg,weight_factor,status\n"
                 "0,3000,0.4,0.3,1.0,pass\n1,9000,0.2,0.3,1.0,no 1-g trim: x\n2,6000,0.5,0.35,1.1,FAIL\n")
    pts = points_from_clearance(p, 5)
    assert [q.index for q in pts] == [0, 2] and pts[1] == SweepPoint(2, 6000.0, 0.5, 0.35, 1.1)


def test_the_published_point_step_is_judged_by_its_criteria():
    """0.5 g step at 15 000 ft / 500 ft/s (measured 2026-12-18: overshoot 0.8 %, error 0.040 g at
    5 s): feasible, within the 15 % overshoot criterion, and each criterion it misses is listed in
    ``failed``."""
    row = fly_point((PUBLISHED, "step", None))
    assert row["feasible"] and not row["aborted"]
    assert row["overshoot_pct"] <= CRITERIA["overshoot_pct"][0]
    for c in ("overshoot_pct", "error_5s_g", "sustained_error_g", "release_error_g"):
        assert (c in row["failed"].split()) == (row[c] > CRITERIA[c][0]), c


@pytest.mark.xfail(strict=True, reason="issue 11 open, measured 2026-12-18: 0.040 g (12-17: 0.041 g) with "
                   "the trims at the reference speed (0.001 g with the trims at the measured Mach, a "
                   "speed feedback the clearance did not see)")
def test_the_published_point_step_meets_the_5_s_criterion():
    row = fly_point((PUBLISHED, "step", None))
    assert row["error_5s_g"] <= CRITERIA["error_5s_g"][0]


def test_the_2g_pull_has_no_5_s_error_and_its_sustained_error_is_measured_at_the_end_of_the_hold():
    """The 2 g pull is released 3 s after its step: its tracking is judged by the sustained-g
    criterion over the last 0.1 s of the hold (2.9-3.0 s after the step), not as a 5-s error, and
    measured from the flight's 1-g trim reading (0.997 g here), the law's reference."""
    from f16_plant.atmosphere import isa1976
    from f16_sim.runner import run
    from f16_sim.scenario import parse

    from f16_fcs import load_schedule

    row = fly_point((PUBLISHED, "pull2g", None))
    assert "error_5s_g" not in row and row["feasible"]
    v = PUBLISHED.mach * float(isa1976(PUBLISHED.altitude_m)[3])
    r = run(parse({"schema_version": 1, "name": "p", "duration_s": 10.0,
                   "initial": {"altitude_m": PUBLISHED.altitude_m, "airspeed_mps": v},
                   "inputs": [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0, "duration_s": 3.0,
                               "amplitude": 1.0}], "sensors": {"noise": False}}), load_schedule())
    k = (r["t_s"] >= 3.9) & (r["t_s"] < 4.0)
    expected = abs((r["nz_g"][k] - r.trim["nz_g"] - r["nz_cmd_limited_g"][k]).mean())
    assert row["sustained_error_g"] == pytest.approx(expected, abs=1e-9)
    assert ("sustained_error_g" in row["failed"]) == (row["sustained_error_g"] > 0.05)


def test_a_release_into_a_state_too_slow_for_the_command_is_reported_apart():
    """Sweep point #5 (7 021 m, M 0.372, xcg 0.336, W 0.904; 1-g trim alpha 9.8 deg): the 0.5 g step
    held 8 s bleeds 116 -> 79 m/s, and from 3 s after the release the 1-g command needs more than
    20 deg alpha, so its release is not judged (its error is kept). At the published point the
    aircraft can make the command and the release is judged."""
    slow = fly_point((SweepPoint(5, 7021.1, 0.3724, 0.3362, 0.9039), "step", None))
    assert slow["release_feasible"] is False and "release_error_g" not in slow
    assert slow["release_error_infeasible_g"] > 0.0 and "release_error_g" not in slow["failed"]
    row = fly_point((PUBLISHED, "step", None))
    assert row["release_feasible"] is True and "release_error_infeasible_g" not in row


def test_tracking_beyond_the_aircraft_is_reported_apart_not_judged():
    """Sweep point #37 (2 560 m, M 0.307, xcg 0.369, W 1.0; 1-g trim alpha 9 deg): the 0.5 g step
    held 8 s bleeds 101 -> 79 m/s, where 1.5 g needs more than 20 deg alpha (the flown alpha stays
    at 17.5 deg because Nz has fallen to 1.18 g): its sustained error (measured 0.31 g) is kept
    apart; 5 s after the step (91 m/s) the aircraft could still make the command and the error
    there is judged. At the published point the whole hold is judged."""
    slow = fly_point((SweepPoint(37, 2560.3, 0.3069, 0.3689, 0.9956), "step", None))
    assert "sustained_error_g" not in slow and slow["sustained_error_infeasible_g"] > 0.05
    assert "sustained_error_g" not in slow["failed"] and "error_5s_g" in slow
    row = fly_point((PUBLISHED, "step", None))
    assert "sustained_error_infeasible_g" not in row and "error_5s_infeasible_g" not in row


def test_full_aft_stick_at_the_published_point_reports_the_aoa_excess():
    row = fly_point((PUBLISHED, "full_aft", None))
    assert row["alpha_excess_deg"] == pytest.approx(row["alpha_max_deg"] - 25.0, abs=0.01)
    assert ("alpha_excess_deg" in row["failed"]) == (row["alpha_excess_deg"] > 2.0)


def test_cli_refuses_a_missing_table(tmp_path, capsys):
    rc = sweep_main(["--clearance", str(tmp_path / "none.csv"), "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and "none.csv" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(("text", "message"), [
    ("a,b\n1,2\n", "missing column(s) ['index', 'altitude_m', 'mach', 'xcg', 'weight_factor', 'status']"),
    ("index,altitude_m,mach,xcg,weight_factor,status\n0,abc,0.4,0.3,1.0,pass\n",
     "line 2: 'altitude_m' = 'abc' is not a number"),
])
def test_cli_names_a_malformed_table(tmp_path, capsys, text, message):
    """Issue 13: a table that is not f16-clear's gave the bare message "'status'"."""
    p = tmp_path / "bad.csv"
    p.write_text(text)
    rc = sweep_main(["--clearance", str(p), "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1, err


def test_the_report_maps_every_flight_and_says_what_is_not_judged(tmp_path):
    """sweep.md links sweep_map.png (a PNG is written), counts the flights meeting every criterion,
    lists each tracking error not judged with its size and gives the strict count beside, and
    states how long after a release the error is judged."""
    from f16_sim.sweep import MANOEUVRES, write_sweep_report

    base = {"index": 1, "altitude_m": 6000.0, "mach": 0.4, "xcg": 0.3, "weight_factor": 1.0, "aborted": ""}
    rows = [base | {"manoeuvre": k, "failed": ""} for k in MANOEUVRES]
    rows[0] |= {"feasible": True, "release_feasible": False, "release_error_infeasible_g": 0.12,
                "sustained_error_infeasible_g": 0.31}
    rows[1] |= {"feasible": True, "release_feasible": True, "release_error_g": 0.07,
                "failed": "release_error_g"}
    rows[2] |= {"error_5s_infeasible_g": 0.01}
    md = write_sweep_report(rows, tmp_path).read_text()
    assert (tmp_path / "sweep_map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "![sweep map](sweep_map.png)" in md and "**3 of 4 flights meet every criterion.**" in md
    assert "release_error_g of 1 (up to 0.12 g, #1 step)" in md
    assert "sustained_error_g of 1 (up to 0.31 g, #1 step)" in md
    assert "error_5s_g of 1 (up to 0.01 g, #1 full_aft)" in md
    assert "2 of 4 flights would meet" in md          # rows 0 (0.12, 0.31) and 1 fail; row 2 is within
    # the release windows, from the manoeuvres' durations: step 15 - 9 - 3 s, pull 10 - 4 - 3 s
    assert "to the end of the flight (step 3 s, pull2g 3 s)" in md
