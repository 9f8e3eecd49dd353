"""Scenario files: every shipped one parses; each malformed field is named; the CLI."""

import subprocess
import sys

import numpy as np
import pytest
from f16_sim.scenario import ScenarioError, load_scenario, parse, shipped

BASE = {"schema_version": 1, "name": "x", "duration_s": 5.0,
        "initial": {"altitude_m": 3000.0, "airspeed_mps": 150.0}}


def test_shipped_set_covers_the_issue():
    names = shipped()
    assert len([n for n in names if n.startswith("nz_")]) >= 6
    assert {"pullup_5g_low_qbar", "pullup_5g_high_qbar", "speed_sweep_3km", "speed_sweep_9km",
            "climb_through_cells", "nz_step_aft_cg", "nz_step_heavy"} <= set(names)
    for n in names:
        sc = load_scenario(n)
        assert sc.duration_s > 0 and sc.name == n


def test_segments():
    sc = parse(BASE | {"inputs": [{"channel": "nz_cmd_g", "kind": "doublet", "start_s": 1.0,
                                   "duration_s": 0.5, "amplitude": 2.0},
                                  {"channel": "nz_cmd_g", "kind": "ramp", "start_s": 0.0,
                                   "duration_s": 4.0, "amplitude": 1.0}]})
    v = sc.channel("nz_cmd_g", np.array([0.5, 1.2, 1.7, 3.0]))
    np.testing.assert_allclose(v, [0.125, 2.3, -1.575, 0.75])


@pytest.mark.parametrize(("edit", "message"), [
    ({"schema_version": 2}, "schema_version must be 1"),
    ({"initial": {"altitude_m": 3000.0}}, "missing key 'initial.airspeed_mps'"),
    ({"inputs": [{"channel": "stick", "kind": "step", "start_s": 1, "amplitude": 1}]}, "'inputs[0].channel'"),
    ({"inputs": [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1, "amplitude": 1}]},
     "missing key 'inputs[0].duration_s'"),
    ({"faults": [{"channel": "alpha_rad", "kind": "melted", "start_s": 1}]}, "'faults[0].kind'"),
    ({"plant_dt_s": 0.003}, "must divide the 10 ms controller frame"),
    ({"duration_s": float("nan")}, "'duration_s' must be finite"),
])
def test_bad_scenarios_name_the_field(edit, message):
    with pytest.raises(ScenarioError, match=message.replace("[", r"\[").replace("]", r"\]")):
        parse(BASE | edit)


def test_cli_help_and_unknown_scenario(tmp_path):
    exe = [sys.executable, "-m", "f16_sim.cli.scenario_cli"]
    out = subprocess.run(exe + ["--help"], capture_output=True, text=True, check=True).stdout
    assert "--all" in out and "nz_step_15kft_500fps" in out
    bad = subprocess.run(exe + ["no_such_scenario", "--out", str(tmp_path)], capture_output=True, text=True)
    assert bad.returncode == 2 and "no such scenario file" in bad.stderr


def test_cli_writes_outputs(tmp_path):
    r = subprocess.run([sys.executable, "-m", "f16_sim.cli.scenario_cli", "nz_step_15kft_500fps", "--quiet",
                        "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for f in ("nz_step_15kft_500fps.npz", "nz_step_15kft_500fps.png", "metrics.md", "metrics.json"):
        assert (tmp_path / f).is_file()
    assert "error_at_5s_g" in (tmp_path / "metrics.md").read_text()


@pytest.mark.slow
def test_no_shipped_scenario_leaves_the_aero_database_or_the_schedule_mach_range():
    """Issue 11: every default flight stays at or below Mach 0.6 (the TP-1538 database's limit):
    the plant never sets its Mach status bit and the law never holds the Mach edge gains
    beyond the top node."""
    import logging

    from f16_sim.runner import run
    from f16_sim.scenario import shipped

    from f16_plant import status

    logging.disable(logging.WARNING)
    try:
        for name in shipped():
            r = run(load_scenario(name))
            assert not r.plant_flags & status.MACH_ABOVE_DATABASE, (name, float(r["mach"].max()))
            assert float(r["mach"].max()) <= 0.6 + 1e-9, name
    finally:
        logging.disable(logging.NOTSET)
