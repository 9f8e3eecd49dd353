"""Integration: the offline scenario runner (f16-scenario) as a user runs it; the README's main
job, f16-sil through the ROS graph, is tested in test_ros_launcher.py."""

import json
import os
import subprocess
import sys
from pathlib import Path


def test_main_job_flies_scenarios_and_writes_plots_and_metrics(tmp_path):
    exe = Path(sys.executable).with_name("f16-scenario")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "f16_sim.cli.scenario_cli"]
    args = ["nz_step_15kft_500fps", "pullup_5g_high_qbar", "--quiet", "--out", str(tmp_path)]
    r = subprocess.run(cmd + args, capture_output=True, text=True, timeout=300, env=os.environ.copy())
    assert r.returncode == 0, r.stderr
    assert "| nz_step_15kft_500fps |" in r.stdout
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert m["pullup_5g_high_qbar"]["aborted"] == "" and m["pullup_5g_high_qbar"]["nz_max_g"] > 4.5
    for name in ("nz_step_15kft_500fps", "pullup_5g_high_qbar"):
        assert (tmp_path / f"{name}.png").exists() and (tmp_path / f"{name}.npz").exists()
