"""Integration: the README's main job (f16-open-loop) as a user runs it, in a subprocess."""

import os
import subprocess
import sys
from pathlib import Path


def test_main_job_runs_and_writes_the_plot(tmp_path):
    exe = Path(sys.executable).with_name("f16-open-loop")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "f16_plant.cli.open_loop"]
    r = subprocess.run(cmd + ["--duration-s", "10", "--out", str(tmp_path)], capture_output=True,
                       text=True, timeout=300, env=os.environ.copy())
    assert r.returncode == 0, r.stderr
    assert "angle of attack" in r.stdout and "Nz (g)" in r.stdout
    assert (tmp_path / "open_loop.png").exists()
