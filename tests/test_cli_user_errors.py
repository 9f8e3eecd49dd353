"""Every command refuses a user mistake with one line naming it and exit status 2, never a
traceback (issue 13: each case below gave a traceback, exit 1, or a silently wrong flight)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCHEDULE = ROOT / "src/f16_fcs/f16_fcs/config/gain_schedule.yaml"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("user_errors")
    (d / "bad.yaml").write_text("schema_version: 1\nname: x\ninitial: {altitude_m: 3000.0\n")
    (d / "untrim.yaml").write_text("schema_version: 1\nname: untrim\nduration_s: 2.0\n"
                                   "initial: {altitude_m: 12000.0, airspeed_mps: 60.0}\n")
    text = SCHEDULE.read_text()
    i = text.index("shape: [")
    (d / "gs_bad.yaml").write_text(text[:i] + "shape: 5 #" + text[i + len("shape: "):])
    return d


def _tool(name: str) -> list[str]:
    return [str(Path(sys.executable).parent / name)]


CASES = [
    ("f16-scenario", ["{d}/untrim.yaml", "--quiet", "--out", "{d}/o"],
     "f16-scenario: no trim for level trim"),
    ("f16-scenario", ["{d}/bad.yaml", "--out", "{d}/o"], "bad.yaml: not valid YAML (line 4, column 1)"),
    ("f16-scenario", ["nz_step_15kft_500fps", "--schedule", "{d}/gs_bad.yaml", "--out", "{d}/o"],
     "gs_bad.yaml: 'fields.k_plant.shape' = 5: Input should be a valid list"),
    ("f16-design", ["--grid", "{d}/bad.yaml", "--no-report", "--schedule", "{d}/s.yaml"],
     "f16-design: {d}/bad.yaml: not valid YAML"),
    ("f16-clear", ["--schedule", "{d}/gs_bad.yaml", "--out", "{d}/c", "--quiet"],
     "'fields.k_plant.shape' = 5"),
    ("f16-sil", ["{d}/untrim.yaml", "--no-record", "--quiet"], "f16-sil: no trim for level trim"),
    ("f16-sil", ["--schedule", "{d}/gs_bad.yaml", "--no-record", "--quiet"], "'fields.k_plant.shape' = 5"),
    ("f16-trim", ["--json", "{d}/no/such/dir/t.json"], "f16-trim: {d}/no/such/dir/t.json: No such file"),
]


@pytest.mark.slow
@pytest.mark.parametrize(("tool", "args", "message"), CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
def test_a_user_mistake_is_one_line_and_exit_2(files, tool, args, message):
    r = subprocess.run(_tool(tool) + [a.format(d=files) for a in args], capture_output=True, text=True,
                       timeout=300, env={"PATH": "/usr/bin:/bin", "OPENBLAS_NUM_THREADS": "1",
                                         "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", "ROS_DOMAIN_ID": "97"})
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert message.format(d=files) in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
