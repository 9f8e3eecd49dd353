"""No orphans (issue 13): when ``f16-sil`` is terminated (SIGTERM) or killed (SIGKILL) mid-flight,
every node process goes with it, long before the flight would have ended, and the recorder
closes the bag (metadata written, readable). Measured before the fix: the five nodes ran on
for 6-11 s with parent PID 1."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("rclpy")


def _nodes(domain_id: int) -> list[int]:
    """PIDs of this test's node processes (its ROS_DOMAIN_ID, an f16 node module)."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit() or int(d.name) == os.getpid():
            continue
        try:
            env = (d / "environ").read_bytes().split(b"\0")
            cmd = (d / "cmdline").read_bytes()
        except OSError:
            continue
        args = cmd.split(b"\0")
        module = args[args.index(b"-m") + 1] if b"-m" in args[:-1] else b""
        ours = f"ROS_DOMAIN_ID={domain_id}".encode() in env
        if ours and module.startswith(b"f16_") and module.endswith(b"_node"):
            out.append(int(d.name))
    return out


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_nodes_die_with_the_launcher_and_the_bag_is_closed(tmp_path, ros_env, domain_id, sig):
    sc = tmp_path / "long.yaml"
    sc.write_text("schema_version: 1\nname: long_flight\nduration_s: 120.0\n"
                  "initial: {altitude_m: 3000.0, airspeed_mps: 190.0}\n"
                  "inputs: [{channel: nz_cmd_g, kind: pulse, start_s: 1.0, duration_s: 2.0, "
                  "amplitude: 0.5}]\n")
    out = tmp_path / "sil"
    p = subprocess.Popen([sys.executable, "-m", "f16_bringup.launcher", str(sc), "--quiet", "--domain-id",
                          str(domain_id), "--out", str(out)], env=ros_env, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 240
        log = out / "logs" / "plant.log"
        while not (log.is_file() and "flying lockstep" in log.read_text()):
            running = p.poll() is None and time.monotonic() < deadline
            assert running, p.stdout.read() if p.poll() is not None else "no flight after 240 s"
            time.sleep(0.2)
        time.sleep(2.0)                                   # the flight is under way
        assert len(_nodes(domain_id)) == 5
        p.send_signal(sig)
        t_sig = time.monotonic()
        p.wait(timeout=60)
        while _nodes(domain_id) and time.monotonic() - t_sig < 20.0:
            time.sleep(0.05)
        left, waited = _nodes(domain_id), time.monotonic() - t_sig
    finally:
        if p.poll() is None:
            p.kill()
        for pid in _nodes(domain_id):
            os.kill(pid, signal.SIGKILL)
    # the 120 s flight runs about a minute of wall time here: nodes still alive 20 s later are orphans
    assert left == [], f"{len(left)} nodes still running {waited:.1f} s after {sig.name}"
    print(f"{sig.name}: every node gone {waited:.2f} s after the signal")   # ~0.2-0.7 s measured
    meta = out / "bag" / "metadata.yaml"
    assert meta.is_file(), "the recorder did not close the bag"
    from f16_bringup.bag import bag_counts

    counts = bag_counts(out / "bag")                   # readable: the MCAP summary was written
    assert counts.get("/clock", 0) > 0 and counts.get("/sensors/imu", 0) > 0, counts
    for f in (out / "logs").glob("*.log"):                # a signal ends the nodes, no callback fails
        assert "FATAL" not in f.read_text(), f.name


@pytest.mark.slow
def test_a_killed_estimator_ends_the_flight_with_its_reason(tmp_path, ros_env, domain_id):
    """Node loss without a restart (issue 13): SIGKILL the estimator mid-flight; ``f16-sil`` ends
    the flight (exit 1) naming the node and its exit, stops the other nodes, prints no
    traceback, and the bag it recorded up to then is closed."""
    out = tmp_path / "sil"
    p = subprocess.Popen([sys.executable, "-m", "f16_bringup.launcher", "sil_default", "--quiet",
                          "--domain-id", str(domain_id), "--out", str(out)], env=ros_env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        log, deadline = out / "logs" / "plant.log", time.monotonic() + 240
        while not (log.is_file() and "flying lockstep" in log.read_text()):
            assert p.poll() is None and time.monotonic() < deadline, "no flight"
            time.sleep(0.2)
        time.sleep(2.0)
        est = [pid for pid in _nodes(domain_id)
               if b"estimator_node" in Path(f"/proc/{pid}/cmdline").read_bytes()]
        assert len(est) == 1
        os.kill(est[0], signal.SIGKILL)
        stdout, stderr = p.communicate(timeout=120)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 1, stdout + stderr
    assert "estimator exited with -9 before the end of the flight" in stderr
    assert "Traceback" not in stderr
    assert _nodes(domain_id) == []
    assert (out / "bag" / "metadata.yaml").is_file()
