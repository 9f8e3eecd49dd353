"""Ctrl-C in a long command-line job (issue 13): one line naming the tool, exit status 130, no
traceback, for a tool that runs worker-free (f16-sweep --jobs 1) and one that runs the design."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

CLEARANCE = Path(__file__).resolve().parents[3] / "docs/clearance/clearance.csv"   # from any cwd
JOBS = {
    "f16-sweep": ["f16_sim.cli.sweep_cli", "--jobs", "1", "--quiet", "--out", "{tmp}/sweep", "--clearance",
                  str(CLEARANCE)],
    "f16-design": ["f16_design.cli.design_cli", "--jobs", "1", "--quiet", "--no-report", "--schedule",
                   "{tmp}/gs.yaml"],
}


@pytest.mark.slow
@pytest.mark.parametrize("tool", sorted(JOBS))
def test_sigint_ends_a_long_job_with_one_line_and_130(tool, tmp_path):
    module, *args = JOBS[tool]
    argv = [a.format(tmp=tmp_path) for a in args]
    code = f"import sys; from {module} import main; print('READY', flush=True); sys.exit(main({argv!r}))"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", PYTHONUNBUFFERED="1")
    p = subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "READY"    # imported: main runs from here on
    time.sleep(3.0)                                   # inside the job (tens of seconds on one core)
    assert p.poll() is None, p.communicate()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130, (out, err)
    assert "Traceback" not in err and err.strip().splitlines()[-1] == f"{tool}: interrupted", err
