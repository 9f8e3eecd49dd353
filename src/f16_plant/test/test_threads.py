"""One math-library thread per process (issue 12, item 9): a CLI limits the BLAS pools it
has loaded, whatever the environment says; the launcher gives its nodes the variables."""

import json
import os
import subprocess
import sys

CHECK = """
import json, numpy
from f16_plant.threads import math_threads
before = math_threads()
from f16_plant.cli.trim_cli import main
main([])
print("THREADS", json.dumps([before, math_threads()]))
"""


def test_a_cli_runs_on_one_blas_thread_whatever_the_environment():
    env = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                                              "MKL_NUM_THREADS")}
    env["OPENBLAS_NUM_THREADS"] = "2"           # what a 2-core machine gives by default
    out = subprocess.run([sys.executable, "-c", CHECK], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    before, after = json.loads(next(x for x in out.stdout.splitlines() if x.startswith("THREADS"))[8:])
    assert before and max(before.values()) == 2          # the pools were multi-threaded
    assert set(after.values()) == {1}


def test_the_launcher_gives_each_node_one_thread(tmp_path):
    from f16_plant.threads import THREAD_ENV

    assert THREAD_ENV == {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    import pytest

    pytest.importorskip("rclpy")
    from f16_bringup.launcher import SilLaunch

    env = SilLaunch("sil_default", tmp_path, domain_id=7).env
    assert {k: env[k] for k in THREAD_ENV} == THREAD_ENV
