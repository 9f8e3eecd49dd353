"""The SIL graph as separate processes through the launcher (issue 6): the default flight
completes, the bag is valid and complete, the measured latency is the configured one, the
lockstep trajectory is the offline runner's; the controller killed and restarted mid-flight."""

from __future__ import annotations

import json
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

from f16_bringup.bag import bag_counts, flight_signals, read_bag, sensor_latency  # noqa: E402
from f16_bringup.launcher import SilLaunch, fly  # noqa: E402
from f16_sim.runner import run  # noqa: E402
from f16_sim.scenario import load_scenario  # noqa: E402


def _short_default(tmp_path, duration_s: float = 6.0) -> tuple[str, int]:
    """(file, frames) of sil_default cut to its first ``duration_s`` (6 s: the 0.5 g and -0.5 g
    pulses, no vane fault; 11 s: and the 3 g ramp with the vane stuck at 8.8 s): for the tests
    whose subject is the graph's isolation, timing or node loss, not the whole scenario; each of
    them flew the whole 16 s before (about 10 s of wall time more per flight here)."""
    import yaml
    from f16_sim.scenario import SCENARIO_DIR

    sc = yaml.safe_load((SCENARIO_DIR / "sil_default.yaml").read_text())
    sc["name"], sc["duration_s"] = f"sil_default_{duration_s:g}s", duration_s
    sc["description"] = f"sil_default's first {duration_s:g} s"
    sc["inputs"] = [i for i in sc["inputs"] if i["start_s"] + i.get("duration_s", 0.0) <= duration_s]
    sc["faults"] = [f for f in sc.get("faults", []) if f["start_s"] < duration_s]
    path = tmp_path / f"sil_default_{duration_s:g}s.yaml"
    path.write_text(yaml.safe_dump(sc, sort_keys=False))
    return str(path), round(duration_s * 100)


@pytest.mark.slow
def test_launcher_flies_the_default_scenario(tmp_path, ros_env, domain_id):
    out = tmp_path / "sil"
    cmd = [
        sys.executable,
        "-m",
        "f16_bringup.launcher",
        "--quiet",
        "--domain-id",
        str(domain_id),
        "--out",
        str(out),
    ]
    p = subprocess.run(cmd, env=ros_env, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    assert "counts match: yes" in p.stdout and "did not fly the law" not in p.stdout
    plant = json.loads((out / "counts" / "plant_timing.json").read_text())
    assert (plant["applied_commands"], plant["dropped_commands"], plant["rejected_commands"]) == (1600, 0, 0)
    for f in ("flight.png", "metrics.json", "summary.md"):
        assert (out / f).is_file(), f
    meta = (out / "bag" / "metadata.yaml").read_text()  # written when the recorder closed the bag
    assert "storage_identifier: mcap" in meta and list((out / "bag").glob("*.mcap"))
    counts = bag_counts(out / "bag")  # re-read with rosbags
    published = {}
    for f in (out / "counts").glob("*.json"):
        if f.stem not in ("recorder", "plant_timing"):
            for k, v in json.loads(f.read_text()).items():
                published[k] = published.get(k, 0) + v
    assert len(published) >= 16 and {t: counts.get(t) for t in published} == published
    msgs = read_bag(out / "bag")
    bad = [(m.msg.name, m.msg.msg) for m in msgs["/rosout"] if m.msg.level >= 40]  # ERROR, FATAL
    assert not bad, bad  # a nominal flight ends without an exception through a callback (issue 12)
    for topic, lat in sensor_latency(msgs).items():
        np.testing.assert_allclose(np.median(lat), 0.020, atol=1e-9, err_msg=topic)
        assert np.mean(np.abs(lat - 0.020) < 1e-9) > 0.99, topic
    sig, r = flight_signals(msgs), run(load_scenario("sil_default"))
    for k in ("nz_g", "alpha_rad", "state_elevator_rad", "elevator_cmd_rad", "alpha_used_rad", "vane_failed"):
        np.testing.assert_allclose(sig[k], r[k], rtol=1e-9, atol=0, err_msg=k)  # lockstep: deterministic


def _kill_and_restart(tmp_path, domain_id, node: str, scenario: str):
    """Fly ``scenario``, SIGKILL ``node`` at 2.5 s of flight and restart it 3.5 s (wall) later;
    the flight must finish (the plant exits 0). Returns the launch and the kill time (s)."""
    launch = SilLaunch(scenario, tmp_path / "sil", domain_id=domain_id)
    state = {"killed": None}

    def hook(lc, mon):
        if state["killed"] is None and mon.t_s >= 2.5:
            lc.kill(node, signal.SIGKILL)
            state["killed"] = mon.t_s
            time.sleep(3.5)
            lc.restart(node)

    res = fly(launch, timeout_s=900, progress=False, hook=hook)
    assert res["error"] == "" and state["killed"] is not None
    assert res["exit"]["plant"] == 0
    return launch, state


@pytest.mark.slow
def test_controller_killed_and_restarted_mid_flight(tmp_path, domain_id):
    """sil_default's first 6 s: SIGKILL the controller at 2.5 s (steady 1.5 g), restart it 3.5 s
    (wall) later (the plant logs its wait once per second after 2 s of it). In lockstep the plant
    waits, so no sim time passes; the new controller engages from the measured elevator and
    the pilot's throttle. The new law starts its command model from zero and fades the pilot's
    held +0.5 g in over 1 s (``f16_fcs.fcs.ENGAGE_FADE_S``). Measured: the elevator-command step
    at the restart depends on the tick the new process engages on, 0.04 deg alone and 0.53-0.54
    deg in the full suite (the measured surface it engages from lags the held command), and Nz is
    0.28-0.38 g off the uninterrupted flight at most (the re-captured references). Bounds: Nz
    within 0.5 g of the uninterrupted flight over the second after the restart and within 1 g
    over 3 s (the step itself is printed, not bounded: the law's rate limit caps it at 0.6 deg)."""
    scenario, frames = _short_default(tmp_path)            # the law's restart, not the vane fault
    launch, state = _kill_and_restart(tmp_path, domain_id, "controller", scenario)
    s, r = flight_signals(read_bag(launch.bag)), run(load_scenario(scenario))
    t = s["t_s"]
    k = int(np.argmax(t >= state["killed"]))
    de = np.degrees(np.abs(np.diff(s["elevator_cmd_rad"][k - 5 : k + 20])))
    print(
        f"restart at {state['killed']:.2f} s: max elevator-command step {de.max():.3f} deg, "
        f"max |dNz| vs uninterrupted {np.max(np.abs(s['nz_g'] - r['nz_g'])):.4f} g"
    )
    w1 = (t >= state["killed"]) & (t <= state["killed"] + 1.0)
    assert np.max(np.abs(s["nz_g"][w1] - r["nz_g"][w1])) < 0.5
    w = (t >= state["killed"]) & (t <= state["killed"] + 3.0)
    assert np.max(np.abs(s["nz_g"][w] - r["nz_g"][w])) < 1.0
    assert np.all((s["nz_g"][k:] > -0.5) & (s["nz_g"][k:] < 5.0))  # flying, no upset
    assert np.all(np.isfinite(s["nz_g"])) and len(t) == frames
    # the plant said what it was waiting for, once per second beyond 2 s of waiting (2-5 lines
    # alone for the 3.5 s pause and the restart, 20 beside a busy test worker where the new process
    # took 20 s to start; unthrottled it would be one per 10 ms timer tick): at least two lines, the
    # first after 2 s, each at least 1 s of waiting after the one before
    waits = [m.msg.msg for m in read_bag(launch.bag)["/rosout"]
             if m.msg.name == "plant" and "of wall time for the command" in m.msg.msg]
    waited = np.array([float(re.search(r"has waited ([0-9.]+) s", w).group(1)) for w in waits])
    assert len(waited) >= 2 and waited[0] >= 2.0 - 0.05, waits
    assert np.all(np.diff(waited) >= 1.0 - 0.1), waits   # two values rounded to 0.1 s: +-0.1 s


@pytest.mark.slow
def test_estimator_killed_and_restarted_mid_flight(tmp_path, domain_id):
    """Issue 13 (node loss), sil_default's first 11 s: SIGKILL the estimator at 2.5 s, restart it
    3.5 s (wall) later. In lockstep the controller waits for the AoA message of every frame, so no
    sim time passes without it; the new estimator starts its filter from the measurements at its
    first frame. The vane is good until 8.8 s, so the flight equals the uninterrupted one until
    then (measured: 0 g of Nz difference); after the vane fails, the restarted filter (6 s old
    instead of 8.8 s) takes over and meets the AoA requirement over 8.8-11 s, the 3 g ramp
    (measured 2026-12-24: 0.0026 deg from the uninterrupted AoA, 0.0013 g of Nz; over the whole
    16 s, with the -3 g step at 12 s, it was 0.0124 deg and 0.0014 g: the in-process graph's
    test_vane_failure_in_the_graph still flies all 16 s)."""
    scenario, frames = _short_default(tmp_path, 11.0)      # through the fault and the 3 g ramp
    launch, state = _kill_and_restart(tmp_path, domain_id, "estimator", scenario)
    s, r = flight_signals(read_bag(launch.bag)), run(load_scenario(scenario))
    t = s["t_s"]
    assert len(t) == frames and np.all(np.isfinite(s["nz_g"]))
    before = t < 8.8
    print(f"max |dNz| vs uninterrupted: {np.max(np.abs(s['nz_g'][before] - r['nz_g'][before])):.3g} g before "
          f"the vane fault, {np.max(np.abs(s['nz_g'] - r['nz_g'])):.3g} g overall; "
          f"AoA used {np.degrees(np.max(np.abs(s['alpha_used_rad'] - r['alpha_used_rad']))):.3g} deg")
    np.testing.assert_allclose(s["nz_g"][before], r["nz_g"][before], atol=1e-6)
    # the controller said what its frame waited for, in its log and on /diagnostics (issue 12)
    msgs = read_bag(launch.bag)
    waits = [st for m in msgs["/diagnostics"] for st in m.msg.status
             if st.name == "f16_fcs: control law" and "waited" in st.message]
    assert waits and all(st.level == 1 and "/estimator/aoa" in st.message for st in waits), waits
    # after the fault the restarted estimator meets the AoA requirement (peak error <= 2.5 deg)
    after = t >= 8.8
    assert np.degrees(np.max(np.abs(s["alpha_used_rad"][after] - s["alpha_rad"][after]))) <= 2.5


@pytest.mark.slow
def test_lockstep_never_goes_without_an_input_on_wall_time(tmp_path, domain_id):
    """Issue 12: two busy-loop processes beside the graph, and the controller's wall-clock input
    timeout at its 10 ms minimum (one frame's chain plant -> estimator -> controller takes longer
    than that on a loaded machine): a lockstep flight still waits for every input, so the bag is
    the offline runner's bit for bit."""
    scenario, frames = _short_default(tmp_path)
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        launch = SilLaunch(scenario, tmp_path / "sil", domain_id=domain_id,
                           params={"controller": {"input_timeout_s": 0.01}})
        res = fly(launch, timeout_s=900, progress=False)
    finally:
        for b in busy:
            b.kill()
            b.wait()
    assert res["error"] == "", res["error"]
    s, r = flight_signals(read_bag(launch.bag)), run(load_scenario(scenario))
    assert len(s["t_s"]) == len(r["t_s"]) == frames
    for k in ("nz_g", "elevator_cmd_rad", "alpha_used_rad"):
        np.testing.assert_allclose(s[k], r[k], rtol=1e-9, atol=0, err_msg=k)


@pytest.mark.parametrize(("args", "says"), [(["--domain-id", "0"], "domain ID must be in 1..101, got 0"),
                                            (["--domain-id", "102"], "got 102"),
                                            (["--timeout-s", "nan"], "--timeout-s must be a positive"),
                                            (["--timeout-s", "-1"], "got -1.0"),
                                            (["--sensor-qos", "best_effort"],
                                             "best_effort is for real-time mode, not lockstep")])
def test_f16_sil_refuses_a_bad_option_by_name(args, says, capsys):
    """Issue 13: domain 0 no longer becomes a random domain, a NaN timeout no longer removes the
    limit: one line naming the value, exit status 2, nothing started."""
    from f16_bringup.launcher import main

    assert main(args) == 2
    err = capsys.readouterr().err
    assert says in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_two_namespaced_flights_share_a_domain_without_mixing(tmp_path, domain_id):
    """Issue 12 (item 6) / 13 (isolation): two five-process flights at the same time in one domain,
    under the namespaces /f16a and /f16b (their /clock too): each bag holds only its own graph's
    topics and equals the offline runner bit for bit."""
    import threading

    from f16_nodes.node_util import GLOBAL_TOPICS

    scenario, frames = _short_default(tmp_path)
    launches = {ns: SilLaunch(scenario, tmp_path / ns, domain_id=domain_id, namespace=ns)
                for ns in ("f16a", "f16b")}
    res = {}
    def fly_one(ns, lc):
        res[ns] = fly(lc, progress=False, timeout_s=300)

    threads = [threading.Thread(target=fly_one, args=item) for item in launches.items()]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=900)
    r = run(load_scenario(scenario))
    for ns, lc in launches.items():
        assert res[ns]["error"] == "", (ns, res[ns]["error"])
        from rosbags.highlevel import AnyReader

        with AnyReader([lc.bag]) as rd:
            topics = {c.topic for c in rd.connections}
        own = topics - GLOBAL_TOPICS                      # /rosout, /parameter_events are ROS-wide
        assert len(own) >= 16 and all(t.startswith(f"/{ns}/") for t in own), topics
        assert f"/{ns}/clock" in topics
        s = flight_signals(read_bag(lc.bag))
        assert len(s["t_s"]) == frames
        for k in ("nz_g", "elevator_cmd_rad", "alpha_used_rad"):
            np.testing.assert_allclose(s[k], r[k], rtol=1e-9, atol=0, err_msg=f"{ns} {k}")


@pytest.mark.slow
def test_a_second_flight_in_a_busy_domain_and_namespace_is_refused(tmp_path, domain_id):
    """Issue 13 (isolation): while one flight runs, a second one in the same domain and
    namespace is refused before any of its processes creates a node (FlightConflictError;
    f16-sil exits 2); the first flight is not disturbed."""
    import threading

    from f16_bringup.launcher import FlightConflictError

    scenario, frames = _short_default(tmp_path)
    first = SilLaunch(scenario, tmp_path / "a", domain_id=domain_id)
    res = {}
    t = threading.Thread(target=lambda: res.setdefault("a", fly(first, progress=False, timeout_s=300)))
    t.start()
    try:
        deadline = time.monotonic() + 120
        while not (first.out / "logs" / "plant.log").exists() or "trimmed" not in (
                first.out / "logs" / "plant.log").read_text():
            assert time.monotonic() < deadline
            time.sleep(0.2)
        second = SilLaunch(scenario, tmp_path / "b", domain_id=domain_id)
        busy = f"domain {domain_id}, namespace '/' already has a flight"
        with pytest.raises(FlightConflictError, match=busy):
            fly(second, progress=False, timeout_s=120)
        # its processes imported while it searched the domain, then ended at the gate, status
        # 0, before creating any node: nothing in their logs, nothing in the domain
        assert set(second.procs) == set(second.specs)
        assert all(p.returncode == 0 for p in second.procs.values())
        assert all(not f.read_text() for f in (second.out / "logs").glob("*.log"))
    finally:
        t.join(timeout=600)
    assert res["a"]["error"] == "", res["a"]["error"]
    s, r = flight_signals(read_bag(first.bag)), run(load_scenario(scenario))
    assert len(s["t_s"]) == frames
    np.testing.assert_allclose(s["nz_g"], r["nz_g"], rtol=1e-9, atol=0)
