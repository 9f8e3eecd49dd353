"""Scenario files: every shipped one parses; each malformed field is named; the CLI."""

import re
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


def _pulse(**kw):
    return {"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0, "duration_s": 1.0, "amplitude": 0.5} | kw


@pytest.mark.parametrize(("edit", "message"), [
    ({"schema_version": 2}, "'schema_version' = 2: Input should be 1"),
    ({"initial": {"altitude_m": 3000.0}}, "missing key 'initial.airspeed_mps'"),
    # issue 13, measured silent acceptance: each of these flew (exit 0) a different flight
    ({"initial": BASE["initial"] | {"xcg_typo": 0.36}},
     "unknown key 'initial.xcg_typo' (allowed: airspeed_mps, altitude_m, gamma_deg, weight_factor, xcg)"),
    ({"faults": [{"channel": "alpha_rad", "kind": "bias", "start_s": 1.0, "valeu": 0.1}]},
     "unknown key 'faults[0].valeu'"),
    ({"tset": {"gain_scale": 2.0}}, "unknown key 'tset'"),
    ({"sensors": {"noise": "false"}}, "'sensors.noise' = 'false': Input should be a valid boolean"),
    ({"duration_s": True}, "'duration_s' = True: Input should be a valid number"),
    ({"estimator": {"order": 2.7}}, "'estimator.order' = 2.7: Input should be 1 or 2"),
    ({"estimator": {"order": "two"}}, "'estimator.order' = 'two'"),
    ({"test": {"extra_delay_s": -1.0}},
     "'test.extra_delay_s' = -1.0: Input should be greater than or equal to 0"),
    ({"test": {"extra_delay_s": 1.0e4}},
     "'test.extra_delay_s' = 10000.0: Input should be less than or equal to 1"),
    ({"inputs": [_pulse(kind="doublet", duration_s=-0.5)]},
     "'inputs[0].duration_s' = -0.5: Input should be greater than 0"),
    ({"inputs": [_pulse(amplitude=1.0e6)]},
     "'inputs[0]': amplitude 1000000.0 of channel nz_cmd_g outside [-4.0, 8.0]"),
    ({"inputs": 5}, "'inputs' = 5: Input should be a valid list"),
    ({"inputs": [{"channel": "stick", "kind": "step", "start_s": 1, "amplitude": 1}]},
     "'inputs[0].channel' = 'stick'"),
    ({"inputs": [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1, "amplitude": 1}]},
     "'inputs[0]': a 'pulse' needs duration_s"),
    ({"inputs": [{"channel": "nz_cmd_g", "kind": "step", "start_s": 1, "amplitude": 1, "duration_s": 2}]},
     "a 'step' has no duration_s"),
    ({"inputs": [_pulse(start_s=9.0)]},
     "inputs[0] starts at 9.0 s, after the end of the flight (duration_s 5.0)"),
    ({"faults": [{"channel": "alpha_rad", "kind": "melted", "start_s": 1}]},
     "'faults[0].kind' = 'melted'"),
    ({"faults": [{"channel": "alpha_rad", "kind": "bias", "start_s": 1}]},
     "a 'bias' fault needs a value"),
    ({"faults": [{"channel": "alpha_rad", "kind": "stuck", "start_s": 1, "value": 0.1}]},
     "a 'stuck' fault takes no value"),
    ({"plant_dt_s": 0.003}, "must divide the 10 ms controller frame"),
    ({"duration_s": float("nan")}, "'duration_s' = nan: Input should be a finite number"),
    ({"duration_s": 1.0e9}, "'duration_s' = 1000000000.0: Input should be less than or equal to 3600"),
    ({"initial": BASE["initial"] | {"altitude_m": 40000.0}},
     "'initial.altitude_m' = 40000.0: Input should be less than or equal to 15240"),
    ({"sensors": {"seed": 1.5}}, "'sensors.seed' = 1.5: Input should be a valid integer"),
    ({"test": {"gain_scale": 1000.0}},
     "'test.gain_scale' = 1000.0: Input should be less than or equal to 100"),
    ({"uncertainty": {"cmq": 1.1}}, "'uncertainty': unknown uncertainty term 'cmq'"),
    ({"uncertainty": {"cm_q": 9.0}}, "'uncertainty': 'cm_q' = 9.0 outside its range [0.0, 3.0]"),
])
def test_bad_scenarios_name_the_field(edit, message):
    with pytest.raises(ScenarioError, match=re.escape(message)):
        parse(BASE | edit)


def test_estimator_switch_and_overrides():
    assert parse(BASE).estimator is None
    assert parse(BASE | {"estimator": False}).estimator is None
    assert parse(BASE | {"estimator": True}).estimator == {}
    assert parse(BASE | {"estimator": {"tau_s": 2.0, "order": 1}}).estimator == {"tau_s": 2.0, "order": 1}


def test_malformed_yaml_names_file_and_line(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("schema_version: 1\nname: x\ninitial: {altitude_m: 3000.0\n")
    with pytest.raises(ScenarioError, match=r"bad.yaml: not valid YAML \(line \d+, column \d+\)"):
        load_scenario(f)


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


def test_a_dispersed_scenario_flies_the_dispersed_aircraft():
    """Issue 14 (item 1): the scenario's uncertainty block reaches the plant: the aircraft is
    trimmed with the dispersed model (a 0.02 c-bar aft shift of the moment reference needs a
    different trim elevator), the nominal scenario is unchanged, and half the pitch damping
    leaves less damping in the response to the same pulse."""
    from f16_sim.runner import run

    pulse = {"inputs": [_pulse(amplitude=1.0, duration_s=0.5)], "sensors": {"noise": False}}
    nom = run(parse(BASE | pulse))
    shifted = run(parse(BASE | pulse | {"uncertainty": {"cm_ref_shift_mac": 0.02}}))
    assert abs(shifted.trim["elevator_rad"] - nom.trim["elevator_rad"]) > np.radians(0.2)
    low_cmq = run(parse(BASE | pulse | {"uncertainty": {"cm_q": 0.5}}))
    assert low_cmq.trim == nom.trim                     # Cm_q is zero at trim (q = 0)
    assert np.max(np.abs(low_cmq["q_rps"] - nom["q_rps"])) > 1e-3
