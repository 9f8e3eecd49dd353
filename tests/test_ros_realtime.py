"""Real-time mode end to end (issue 13, item 7): the plant paces on the wall clock, and the
summary tells the truth about the flight whatever the machine's load (no wall-clock deadline
is asserted): every command the controller sent is accounted for, the timing statistics are
reported, and a flight that did not fly the law exits 1 naming why. The sensor streams fly the
best-effort sensor-data profile (issue 12, item 7)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml

pytest.importorskip("rclpy")

from f16_bringup.bag import bag_counts  # noqa: E402
from f16_sim.scenario import SCENARIO_DIR  # noqa: E402


@pytest.mark.slow
def test_a_real_time_flight_accounts_for_every_command(tmp_path, ros_env, domain_id):
    d = yaml.safe_load((SCENARIO_DIR / "sil_default.yaml").read_text())
    d.update(name="rt_short", duration_s=4.0,
             inputs=[{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0, "duration_s": 2.0,
                      "amplitude": 0.5}])
    d.pop("faults", None)
    sc = tmp_path / "rt_short.yaml"
    sc.write_text(yaml.safe_dump(d))
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "f16_bringup.launcher", str(sc), "--mode", "realtime",
                        "--sensor-qos", "best_effort", "--quiet", "--domain-id", str(domain_id),
                        "--out", str(out)],
                       env=ros_env, capture_output=True, text=True, timeout=600)
    assert p.returncode in (0, 1), p.stdout[-3000:] + p.stderr[-3000:]
    assert "Traceback" not in p.stderr
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosReliability

    with AnyReader([out / "bag"]) as r:             # the sensor-data profile, as asked for
        imu = next(c for c in r.connections if c.topic == "/sensors/imu").ext.offered_qos_profiles[0]
    assert (imu.reliability, imu.durability) == (QosReliability.BEST_EFFORT, QosDurability.VOLATILE)
    plant = json.loads((out / "counts" / "plant_timing.json").read_text())
    sent = json.loads((out / "counts" / "controller.json").read_text())["/fcs/actuator_cmd"]
    assert plant["frames"] == 400                                   # 4 s of 10 ms frames
    outcomes = ("applied_commands", "rejected_commands", "dropped_commands", "replayed_commands",
                "after_end_commands")
    # at most one command per frame; fewer when the controller falls behind the wall clock (in a
    # loaded fresh-clone CI run, 2026-12-23: engaged at 0.41 s, 1 s behind, 177 sent, 155 dropped as
    # late, exit 1 "did not fly the law"): the books must balance either way
    assert 0 < sent <= 400 and bag_counts(out / "bag")["/fcs/actuator_cmd"] == sent
    received = sum(plant[k] for k in outcomes)               # each command the plant got, by fate
    summary = (out / "summary.md").read_text()
    for k in outcomes:
        assert f"| {k[:-len('_commands')].replace('_', ' ')} | {plant[k]} |" in summary, k
    # what the plant never received (in transit when it ended) is shown, not lost from the books
    assert f"| sent by the controller, not received | {sent - received} |" in summary
    assert plant["applied_commands"] > 0
    med, p99 = plant["frame_interval_median_s"], plant["frame_interval_p99_s"]
    assert f"| frame period (tick to tick) | {1e3 * med:.2f} | {1e3 * p99:.2f} |" in summary
    assert 0.0 < med <= p99
    lies = plant["dropped_commands"] > 0 or plant["rejected_commands"] > 0
    if lies:
        assert p.returncode == 1 and "did not fly the law" in summary
        assert f"f16-sil: the plant dropped {plant['dropped_commands']} commands" in p.stderr \
            or plant["dropped_commands"] == 0
    if p.returncode == 0:
        assert not lies and "did not fly the law" not in summary
