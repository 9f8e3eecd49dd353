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


SWALLOWED = """
import ctypes, os, signal, sys
from f16_plant.cli.entry import cli_entry

@cli_entry("f16-x")
def main(argv=None):
    # numba's LLVM object-cache hook is a ctypes callback: a Ctrl-C landing inside one is printed as
    # "Exception ignored" and numba then fails with "RuntimeError: no compiled object yet" (CI, stop 27)
    hook = ctypes.CFUNCTYPE(None)(lambda: os.kill(os.getpid(), signal.SIGINT))
    hook()
    if {fail}:
        raise RuntimeError("no compiled object yet for <Library '_assemble'>")
    return 0

sys.exit(main([]))
"""


@pytest.mark.parametrize("fail", [True, False], ids=["then-an-unrelated-error", "then-the-job-returns"])
def test_a_sigint_swallowed_in_a_ctypes_callback_still_ends_with_130(fail):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([sys.executable, "-c", SWALLOWED.format(fail=fail)], env=env, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 130, p.stderr
    assert "Traceback" not in p.stderr and p.stderr.strip().splitlines()[-1] == "f16-x: interrupted", p.stderr


IN_COMPILER = """
import os, signal, sys, time
from f16_plant.cli.entry import cli_entry

COMPILER = '''
def compile_kernel():
    os.kill(os.getpid(), signal.SIGINT)       # Ctrl-C while numba compiles
    for _ in range(20):
        time.sleep(0.01)
    print("compiled", flush=True)
'''
space = {{"__name__": "numba.core.fake_codegen", "os": os, "signal": signal, "time": time}}
exec(COMPILER, space)

@cli_entry("f16-x")
def main(argv=None):
    space["compile_kernel"]()
    for _ in range(600):                       # the job proper: 60 s unless interrupted
        time.sleep(0.1)
    print("finished", flush=True)
    return 0

sys.exit(main([]))
"""


def test_a_sigint_while_numba_compiles_waits_for_the_compiler_then_ends_the_job():
    """Not raised inside numba's own code (where it would be lost), the KeyboardInterrupt lands in the
    job right after the compiler returns: the job does not run on to its end."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([sys.executable, "-c", IN_COMPILER.format()], env=env, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 130, p.stderr
    assert p.stdout.split() == ["compiled"], p.stdout
    assert "Traceback" not in p.stderr and p.stderr.strip().splitlines()[-1] == "f16-x: interrupted", p.stderr
