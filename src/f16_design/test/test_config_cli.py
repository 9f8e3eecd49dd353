"""Design config validation (each error names its field) and the f16-design command line."""

import re
import subprocess
import sys

import pytest
import yaml
from f16_design.config import DEFAULT_DESIGN, ConfigError, load_design_config


def write(tmp_path, edit):
    d = yaml.safe_load(DEFAULT_DESIGN.read_text())
    edit(d)
    p = tmp_path / "design.yaml"
    p.write_text(yaml.safe_dump(d))
    return p


def test_default_config_loads_in_si():
    cfg = load_design_config(actuator_bandwidth_rad_s=20.2)
    assert cfg.delay_s == 0.08
    assert cfg.elevator_max_rad == pytest.approx(0.0872665, rel=1e-6)
    assert cfg.analysis.stick_force_per_g_n == pytest.approx(22.2411, rel=1e-5)   # 5 lbf
    assert cfg.analysis.sensors["q_rps"].kind == "second_order"


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["synthesis"].pop("delay_s"), "missing key 'synthesis.delay_s'"),
    (lambda d: d["analysis"]["sensors"]["alpha_rad"].update(kind="third_order"),
     "'analysis.sensors.alpha_rad.kind' = 'third_order': Input should be 'none', 'first_order' or"),
    (lambda d: d["analysis"].update(pade_order=2),
     "'analysis.pade_order' = 2: Input should be greater than or equal to 3"),
    (lambda d: d["synthesis"].update(speed_term_g_per_mps=1e-3),
     "'synthesis.speed_term_g_per_mps' = 0.001: Input should be less than 0"),
    (lambda d: d["synthesis"].update(error_max_g=float("nan")),
     "'synthesis.error_max_g' = nan: Input should be a finite number"),
    (lambda d: d["requirements"].update(cap=[0.28]),
     "'requirements.cap' = [0.28]: List should have at least 2"),
    (lambda d: d["tuning"].update(weight_scale=[]),
     "'tuning.weight_scale' = []: List should have at least 1"),
    # issue 13: unknown keys, coerced types and unordered ranges are refused
    (lambda d: d["synthesis"].update(dealy_s=0.1), "unknown key 'synthesis.dealy_s' (allowed: delay_s,"),
    (lambda d: d["analysis"].update(omega_points="1200"),
     "'analysis.omega_points' = '1200': Input should be a"),
    (lambda d: d["analysis"].update(pade_order=5.5),
     "'analysis.pade_order' = 5.5: Input should be a valid int"),
    (lambda d: d["clearance"].update(xcg=[0.38, 0.25]),
     "'clearance.xcg' = [0.38, 0.25]: must be [low, high]"),
    (lambda d: d["clearance"].update(mach=[0.2, 0.8]), "mach must stay within the aero database"),
    (lambda d: d["analysis"].update(omega_min_rad_s=400.0), "omega_min_rad_s (400.0) must be below"),
])
def test_bad_config_names_the_field(tmp_path, edit, message):
    with pytest.raises(ConfigError, match=re.escape(message)):
        load_design_config(write(tmp_path, edit), actuator_bandwidth_rad_s=20.2)


def test_cli_help_and_bad_jobs():
    exe = [sys.executable, "-m", "f16_design.cli.design_cli"]
    out = subprocess.run(exe + ["--help"], capture_output=True, text=True, check=True).stdout
    assert "--jobs" in out and "--schedule" in out and "--report-dir" in out
    bad = subprocess.run(exe + ["--jobs", "0"], capture_output=True, text=True)
    assert bad.returncode == 2 and "--jobs must be at least 1" in bad.stderr


def test_cli_reports_a_bad_config_without_traceback(tmp_path):
    p = write(tmp_path, lambda d: d["synthesis"].pop("delay_s"))
    r = subprocess.run([sys.executable, "-m", "f16_design.cli.design_cli", "--config", str(p),
                        "--quiet", "--schedule", str(tmp_path / "s.yaml")], capture_output=True, text=True)
    assert r.returncode == 2
    assert "missing key 'synthesis.delay_s'" in r.stderr and "Traceback" not in r.stderr


def test_cli_says_in_one_line_when_the_designs_cannot_fill_the_grid(tmp_path):
    """A grid whose every node is beyond 1-g trim within its alpha limit (11-12 km at Mach 0.2:
    qbar near 1 kPa) designs nothing: exit 1, one line naming why, no schedule written, no
    traceback (the same path as a node with no designed node on its Mach or altitude line)."""
    grid = tmp_path / "grid.yaml"
    grid.write_text(yaml.safe_dump({"schema_version": 1, "altitude_m": [11000.0, 12192.0],
                                    "mach": [0.2, 0.22], "xcg": [0.30, 0.35], "weight_factor": [1.0],
                                    "trim_alpha_max_deg": 15.0}))
    out = tmp_path / "s.yaml"
    r = subprocess.run([sys.executable, "-m", "f16_design.cli.design_cli", "--grid", str(grid), "--quiet",
                        "--no-report", "--schedule", str(out)], capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "no schedule written: no grid point was designed" in r.stderr
    assert "0 of 8 grid nodes designed: 8 do not trim" in r.stderr
    assert not out.exists()
