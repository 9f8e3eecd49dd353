"""The SIL graph in one process on one executor, lockstep (issue 6): equal to the offline runner,
the vane failure flown through the graph, bad messages rejected, a missing stream's failsafe,
a bad gain schedule refused. Timing is sim time only (no wall-clock assertion)."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import yaml

pytest.importorskip("rclpy")

from f16_bringup.bag import bag_counts, flight_signals, read_bag, sensor_latency  # noqa: E402
from f16_bringup.graph import InProcessGraph  # noqa: E402
from f16_nodes.node_util import STREAM_QOS
from f16_nodes.topics import COMMAND, INJECT, SENSOR_TOPICS, msg_class, typed  # noqa: E402
from f16_sim.runner import run  # noqa: E402
from f16_sim.scenario import SCENARIO_DIR, load_scenario  # noqa: E402
from std_msgs.msg import String  # noqa: E402


@pytest.fixture(scope="module")
def sil_default(tmp_path_factory):
    """The default SIL flight through the in-process graph, recorded, and the offline run; in the
    domain this pytest process claimed (``conftest.py``), no other test's."""
    bag = tmp_path_factory.mktemp("graph") / "bag"
    with InProcessGraph("sil_default", int(os.environ["ROS_DOMAIN_ID"]), bag_dir=bag) as g:
        g.run(timeout_s=600)
        published = {}
        for name, n in g.nodes.items():
            if name != "recorder":
                for k, v in n.published.items():
                    published[k] = published.get(k, 0) + v
    msgs = read_bag(bag)
    return {
        "bag": bag,
        "msgs": msgs,
        "sig": flight_signals(msgs),
        "published": published,
        "offline": run(load_scenario("sil_default")),
    }


@pytest.mark.slow
def test_inprocess_graph_equals_the_offline_runner(sil_default):
    """Every signal the runner records (truth, state, the sample the law read, commands, status,
    estimator) is bit-identical through the graph: the adapters add nothing. Only t_s differs,
    by rounding (stamp ns * 1e-9 against i * dt, < 1e-15 s)."""
    sig, r = sil_default["sig"], sil_default["offline"]
    assert len(sig["t_s"]) == len(r["t_s"]) == 1600
    np.testing.assert_allclose(sig["t_s"], r["t_s"], rtol=0, atol=1e-12)
    for k, v in r.signals.items():
        if k != "t_s":
            np.testing.assert_allclose(sig[k], v, rtol=1e-9, atol=0, equal_nan=True, err_msg=k)


@pytest.mark.slow
def test_bag_counts_equal_the_published_counts(sil_default):
    counts = bag_counts(sil_default["bag"])
    pub = sil_default["published"]
    assert set(pub) >= {t.name for t in SENSOR_TOPICS} | {"/clock", "/fcs/actuator_cmd", "/estimator/aoa"}
    assert {t: counts.get(t) for t in pub} == pub
    assert pub["/fcs/actuator_cmd"] == 1600 and pub["/sensors/imu"] == 2 * 1608  # 200 Hz incl. warm-up


@pytest.mark.slow
def test_sensor_latency_in_the_bag_is_the_configured_latency(sil_default):
    """log time (sim time at publication) - stamp (measurement time) = 20 ms for every message."""
    for topic, lat in sensor_latency(sil_default["msgs"]).items():
        assert len(lat) >= 1598, topic  # measured after flight time 0 and delivered
        np.testing.assert_allclose(lat, 0.020, atol=1e-9, err_msg=topic)


@pytest.mark.slow
def test_vane_failure_in_the_graph(sil_default):
    """The vane sticks at 8.8 s mid-pull-up: declared within 0.5 s (0.41 s measured; the monitor
    needs the vane to stop following the estimate by 3 deg for 0.1 s), the law then flies the
    estimate within 1 deg of the true AoA (0.55 deg measured; it flies it from 20 ms before, while
    the vane is suspect, diagnostics WARN), and Nz stays within 0.2 g of the
    same flight without the fault (0.126 g measured; issue 5's switchover transient budget)."""
    s = sil_default["sig"]
    t, failed = s["t_s"], s["vane_failed"] > 0
    assert not failed[t < 8.8].any()
    t_fail = t[np.argmax(failed)]
    assert 8.8 < t_fail <= 9.3
    after = t >= t_fail
    err = np.degrees(np.abs(s["alpha_used_rad"] - s["alpha_rad"]))[after]
    assert err.max() < 1.0
    est = [
        (m.stamp_ns, st)
        for m in sil_default["msgs"]["/diagnostics"]
        for st in m.msg.status
        if st.name == "f16_estimator: AoA vane"
    ]
    first_error = min(ns for ns, st in est if st.level == 2)  # DiagnosticStatus.ERROR
    assert (first_error - 100_000_000) * 1e-9 == pytest.approx(t_fail, abs=1e-9)  # flight time 0 = 0.1 s
    # before the declaration: OK, or WARN exactly at the frames the vane is suspect (the law on the
    # estimate undeclared: 9.19-9.20 s here)
    assert all(st.level in (0, 1) for ns, st in est if ns < first_error)
    warn_t = {round((ns - 100_000_000) * 1e-9, 6) for ns, st in est if st.level == 1}
    suspect_t = [round(x, 6) for x in t[s["vane_suspect"] > 0]]
    assert suspect_t and suspect_t[0] in warn_t and warn_t <= set(suspect_t)
    healthy = run(replace(load_scenario("sil_default"), faults=()))
    assert not np.any(healthy["vane_failed"] > 0)
    assert np.max(np.abs(s["nz_g"] - healthy["nz_g"])) < 0.2


def _scenario_file(tmp_path, base: str, **changes) -> str:
    d = yaml.safe_load((SCENARIO_DIR / f"{base}.yaml").read_text()) | changes
    p = tmp_path / f"{d['name']}.yaml"
    p.write_text(yaml.safe_dump(d))
    return str(p)


@pytest.mark.slow
def test_nan_and_out_of_range_messages_are_rejected(tmp_path, domain_id):
    """NaN airspeed messages (a dropout on /sensors/air_data) and out-of-range ones (+1000 m/s)
    are rejected by the controller with a logged error, the last good value held; a NaN command
    and an out-of-range one on /fcs/actuator_cmd are rejected by the plant; the flight goes on."""
    sc = _scenario_file(tmp_path, "nz_step_15kft_500fps", duration_s=3.0, name="reject_test")
    bag = tmp_path / "bag"
    state = {"sent": False}

    def hook(g):
        if not state["sent"] and g.flight_time_s() >= 0.5:
            node = g.nodes["scenario"]
            pub = node.create_publisher(String, INJECT, STREAM_QOS)
            pub.publish(
                String(
                    data=yaml.safe_dump(
                        {
                            "faults": [
                                {"channel": "vt_mps", "kind": "dropout", "start_s": 1.0, "duration_s": 0.05},
                                {
                                    "channel": "vt_mps",
                                    "kind": "bias",
                                    "start_s": 2.0,
                                    "duration_s": 0.05,
                                    "value": 1000.0,
                                },
                            ]
                        }
                    )
                )
            )
            cmd = node.create_publisher(msg_class(COMMAND), "/fcs/actuator_cmd", STREAM_QOS)
            tick = g.plant.tick_ns
            cmd.publish(
                typed(msg_class(COMMAND), tick, ("throttle", "elevator_rad", "aileron_rad", "rudder_rad"),
                      (0.3, math.nan, 0.0, 0.0))
            )
            cmd.publish(
                typed(msg_class(COMMAND), tick, ("throttle", "elevator_rad", "aileron_rad", "rudder_rad"),
                      (0.3, 1.0, 0.0, 0.0))
            )
            state["sent"] = True

    with InProcessGraph(sc, domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300, hook=hook)
        assert g.plant.done and not g.plant.sim.aborted
        assert g.plant.cmds.rejected == 2
        rejected = g.nodes["controller"].fcs.status.rejected_total["vt_mps"]
    assert 8 <= rejected <= 14  # 5 NaN + 5 biased 100-Hz samples, each held until the next
    msgs = read_bag(bag)
    logs = [m.msg.msg for m in msgs["/rosout"]]
    assert any("rejected command" in x and "elevator_rad=nan" in x for x in logs)
    assert any("rejected command" in x and "elevator_rad=1.0" in x for x in logs)
    assert any("rejected sensor values ['vt_mps']" in x for x in logs)
    s = flight_signals(msgs)
    assert np.count_nonzero(s["input_faults"]) == rejected  # flagged in /fcs/status
    # the 0.5 g step itself, Nz minus its trim reading (the first sample; 0.995 g here) minus the
    # command: 0.496 g at the step, offline without the bad messages; the bound leaves 0.1 g
    # over that for the held samples (not measured apart)
    assert np.max(np.abs(s["nz_g"] - s["nz_g"][0] - s["nz_cmd_g"])) < 0.6


@pytest.mark.slow
def test_missing_sensor_stream_puts_the_law_in_failsafe_hold(tmp_path, domain_id):
    """/sensors/imu lost from 1.0 to 1.5 s: once its newest sample is older than 60 ms the law
    holds its last command (failsafe, diagnostics ERROR), and re-engages when the IMU is back."""
    sc = _scenario_file(tmp_path, "nz_step_15kft_500fps", duration_s=4.0, name="failsafe_test")
    state = {"sent": False}

    def hook(g):
        if not state["sent"] and g.flight_time_s() >= 0.2:
            pub = g.nodes["scenario"].create_publisher(String, INJECT, STREAM_QOS)
            pub.publish(
                String(
                    data=yaml.safe_dump(
                        {
                            "loss": {
                                "topics": ["/sensors/imu"],
                                "probability": 1.0,
                                "start_s": 1.0,
                                "end_s": 1.5,
                            }
                        }
                    )
                )
            )
            state["sent"] = True

    bag = tmp_path / "bag"
    with InProcessGraph(sc, domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300, hook=hook)
        assert g.plant.done and not g.plant.sim.aborted
    msgs = read_bag(bag)
    s = flight_signals(msgs)
    t, fs = s["t_s"], s["failsafe"] > 0
    # the last IMU message before the loss is published at 0.995 s, measured at 0.975 s: stale
    # (older than 60 ms) from the 1.04 s tick; the first one after it is published at 1.5 s
    assert fs.any() and t[fs][0] == pytest.approx(1.04, abs=1e-9)
    assert t[fs][-1] == pytest.approx(1.49, abs=1e-9) and np.count_nonzero(fs) == 46
    assert np.ptp(s["elevator_cmd_rad"][fs]) == 0.0  # held
    diag = [st for m in msgs["/diagnostics"] for st in m.msg.status if st.name == "f16_fcs: control law"]
    assert any(st.level == 2 and "failsafe" in st.message for st in diag)
    end = t > 3.0
    # Nz minus its trim reading minus the command after 3 s: 0.046 g offline without the loss
    assert np.max(np.abs(s["nz_g"][end] - s["nz_g"][0] - s["nz_cmd_g"][end])) < 0.1


@pytest.mark.slow
def test_added_latency_shows_in_the_bag(tmp_path, domain_id):
    """30 ms of added latency on /sensors/air_data from 1.0 to 2.0 s: the 100 messages due in that
    second are logged 50 ms after their measurement time; the topic stays in order, so the two due
    at 2.00 and 2.01 s wait for the last delayed one (40 and 30 ms); all others 20 ms. No
    failsafe (its limit is 60 ms)."""
    sc = _scenario_file(tmp_path, "nz_step_15kft_500fps", duration_s=3.0, name="delay_test")
    state = {"sent": False}

    def hook(g):
        if not state["sent"] and g.flight_time_s() >= 0.2:
            pub = g.nodes["scenario"].create_publisher(String, INJECT, STREAM_QOS)
            delay = {"topics": ["/sensors/air_data"], "extra_s": 0.03, "start_s": 1.0, "end_s": 2.0}
            pub.publish(String(data=yaml.safe_dump({"delay": delay})))
            state["sent"] = True

    bag = tmp_path / "bag"
    with InProcessGraph(sc, domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300, hook=hook)
    msgs = read_bag(bag)
    lat = sensor_latency(msgs)
    air = lat["/sensors/air_data"]
    for latency_s, n in ((0.050, 100), (0.040, 1), (0.030, 1), (0.020, len(air) - 102)):
        assert np.count_nonzero(np.abs(air - latency_s) < 1e-9) == n, latency_s
    stamps = [m.stamp_ns for m in msgs["/sensors/air_data"]]
    assert stamps == sorted(stamps)
    np.testing.assert_allclose(lat["/sensors/vanes"], 0.020, atol=1e-9)
    assert not np.any(flight_signals(msgs)["failsafe"] > 0)


def test_topic_channels_share_rate_and_latency():
    from f16_nodes.topics import check_topic_grouping
    from f16_plant.sensors import DEFAULT_CHANNELS, channels_with

    check_topic_grouping(DEFAULT_CHANNELS)
    with pytest.raises(ValueError, match="/sensors/vanes"):
        check_topic_grouping(channels_with(beta_rad={"latency_s": 0.03}))


def test_bad_gain_schedule_refuses_to_start(tmp_path, ros_env):
    bad = tmp_path / "bad_schedule.yaml"
    bad.write_text("schema_version: 1\nunits: {}\n")
    p = subprocess.run(
        [sys.executable, "-m", "f16_nodes.controller_node", "--ros-args", "-p", f"schedule_file:={bad}"],
        env=ros_env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 2
    assert "refusing to start" in p.stderr and str(bad) in p.stderr


@pytest.mark.slow   # six interpreter starts with the ROS imports (~2 s each): CI, not the fast tier
@pytest.mark.parametrize(
    "module",
    [
        "f16_nodes.plant_node",
        "f16_nodes.estimator_node",
        "f16_nodes.controller_node",
        "f16_nodes.scenario_node",
        "f16_bringup.recorder_node",
        "f16_bringup.launcher",
    ],
)
def test_every_executable_has_help(module, ros_env):
    p = subprocess.run(
        [sys.executable, "-m", module, "--help"], env=ros_env, capture_output=True, text=True, timeout=120
    )
    assert p.returncode == 0 and "usage:" in p.stdout, p.stderr


def test_start_only_parameters_refuse_a_change_mid_flight(domain_id):
    """Issue 12: every node's parameters are start-only (read-only after the launch-time
    overrides): a set-parameter request is refused, the value stays."""
    from rclpy.parameter import Parameter

    with InProcessGraph("sil_default", domain_id) as g:
        for name, node in g.nodes.items():
            names = [p for p in node._parameters if p != "use_sim_time"]
            assert names, name
            for p in names:
                old = node.get_parameter(p).value
                res = node.set_parameters([Parameter(p, value=old)])[0]
                assert not res.successful, (name, p)
                assert node.get_parameter(p).value == old


@pytest.mark.slow
def test_the_bag_carries_qos_and_type_hashes(sil_default):
    """Issue 12 (item 7): every topic's metadata has its publishers' QoS as discovered (reliability,
    durability, deadlines; history and depth are not in DDS discovery, as with ``ros2 bag record``),
    so a replay restores the latched /plant/trim, and a RIHS01 type hash."""
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosReliability

    with AnyReader([sil_default["bag"]]) as r:
        conns = {c.topic: c for c in r.connections}
    for topic, c in conns.items():
        assert c.ext.offered_qos_profiles, topic
        assert c.digest.startswith("RIHS01_"), (topic, c.digest)
    trim = conns["/plant/trim"].ext.offered_qos_profiles[0]
    assert trim.durability == QosDurability.TRANSIENT_LOCAL and trim.reliability == QosReliability.RELIABLE
    imu = conns["/sensors/imu"].ext.offered_qos_profiles[0]   # history / depth: not in DDS discovery
    assert imu.reliability == QosReliability.RELIABLE
    for topic in ("/truth/state", "/diagnostics", "/clock"):             # logs: volatile
        assert conns[topic].ext.offered_qos_profiles[0].durability == QosDurability.VOLATILE, topic


@pytest.mark.slow
@pytest.mark.parametrize("body, named", [
    ("    max_ags_s: 0.06\n", "unknown parameter(s) ['max_ags_s'] for node 'controller'"),
    ("    max_age_s: \"abc\"\n", "'max_age_s' to 'abc' of type 'STRING', expecting type 'DOUBLE'"),
    ("    gain_scale: 1000.0\n", "(1000.0)"),
    ("  - 1\n", "Couldn't parse params file"),
])
def test_a_bad_params_file_is_refused_by_name(tmp_path, ros_env, body, named):
    """Issue 13: a node's parameters file goes through a strict check too: a key the node does not
    declare (rclpy would keep it unused, silently), a wrong type, a value outside the declared
    range and a malformed file each give one 'refusing to start' line naming it, and exit 2."""
    f = tmp_path / "controller.yaml"
    f.write_text("/**/controller:\n  ros__parameters:\n" + body)
    p = subprocess.run([sys.executable, "-m", "f16_nodes.controller_node", "--ros-args", "--params-file",
                        str(f)], env=ros_env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    refusals = [line for line in p.stderr.splitlines() if "refusing to start" in line]
    assert len(refusals) == 1 and named in refusals[0], p.stderr
    assert "Traceback" not in p.stderr


@pytest.mark.slow
def test_a_loss_window_flies_the_same_in_the_graph_and_offline(tmp_path, domain_id):
    """Issue 12: the scenario's transport fault (/sensors/imu lost from 1.0 to 1.5 s) flown by the
    in-process graph and by the offline runner (the same link and sample hold, the same mode
    logic): the failsafe hold on the same 46 frames (1.04-1.49 s), the re-engage, and the whole
    flight equal bit for bit."""
    sc = _scenario_file(tmp_path, "nz_step_15kft_500fps", duration_s=3.0, name="loss_window",
                        transport={"loss": {"topics": ["/sensors/imu"], "probability": 1.0,
                                            "start_s": 1.0, "end_s": 1.5}})
    bag = tmp_path / "bag"
    with InProcessGraph(sc, domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300)
    s, r = flight_signals(read_bag(bag)), run(load_scenario(sc))
    for name, sig in (("graph", s), ("offline", r)):
        t, fs = sig["t_s"], sig["failsafe"] > 0
        assert np.count_nonzero(fs) == 46, name
        assert t[fs][0] == pytest.approx(1.04, abs=1e-9) and t[fs][-1] == pytest.approx(1.49, abs=1e-9), name
    assert len(s["t_s"]) == len(r["t_s"]) == 300
    for k in ("nz_g", "alpha_rad", "elevator_cmd_rad", "failsafe", "state_elevator_rad"):
        np.testing.assert_allclose(s[k], r[k], rtol=1e-9, atol=0, err_msg=k)


@pytest.mark.slow
def test_a_dispersed_aircraft_flies_the_same_in_the_graph_and_offline(tmp_path, domain_id):
    """Issue 14 (item 1): a model dispersion in the scenario (less pitch damping, the neutral point
    0.01 c-bar aft, a slower elevator, 20 ms more delay) reaches the graph's plant as it reaches the
    offline runner's: the same dispersed trim and the whole flight equal bit for bit, and unlike
    the nominal flight."""
    disp = {"cm_q": 0.6, "cm_ref_shift_mac": 0.01, "elevator_rate": 0.8, "delay_s": 0.02}
    sc = _scenario_file(tmp_path, "nz_step_15kft_500fps", duration_s=3.0, name="dispersed", uncertainty=disp)
    bag = tmp_path / "bag"
    with InProcessGraph(sc, domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300)
    s, r = flight_signals(read_bag(bag)), run(load_scenario(sc))
    nominal = run(replace(load_scenario(sc), uncertainty={}))
    assert len(s["t_s"]) == len(r["t_s"]) == 300
    for k in ("nz_g", "alpha_rad", "elevator_cmd_rad", "state_elevator_rad"):
        np.testing.assert_allclose(s[k], r[k], rtol=1e-9, atol=0, err_msg=k)
    assert np.max(np.abs(r["nz_g"] - nominal["nz_g"])) > 0.01
    assert abs(r.trim["elevator_rad"] - nominal.trim["elevator_rad"]) > 1e-3


class _SerialClient:
    """What ``run_worst_case`` needs of a Dask client, in this process (no cluster)."""

    def map(self, fn, xs, pure=False):
        return [fn(x) for x in xs]

    def gather(self, futures):
        return futures


def test_a_campaign_worst_case_file_flies_unchanged_in_the_graph(tmp_path, domain_id):
    """Issue 14 (item 2): the scenario file a worst-case search writes (dispersed flight
    condition and model, its sensor seed) is flown by the graph exactly as by the offline runner."""
    from f16_sim.campaign import load_campaign, run_worst_case

    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump({
        "schema_version": 1, "name": "wc", "seed": 5, "samples": 2, "sampling": "lhs", "duration_s": 3.0,
        "scenarios": ["campaign_step_pull"],
        "flight": {"altitude_m": {"dist": "uniform", "low": 3000.0, "high": 6000.0},
                   "mach": {"dist": "uniform", "low": 0.4, "high": 0.6}},
        "dispersions": {"cm_q": {"dist": "uniform", "low": 0.8, "high": 1.2}},
        "worst_case": {"criterion": "overshoot_pct", "scenario": "campaign_step_pull", "maxiter": 1,
                       "popsize": 5, "seed": 1}}))
    c = load_campaign(p)
    res = run_worst_case(c, c.worst_case[0], _SerialClient(), tmp_path)
    sc = load_scenario(res["scenario"])
    assert sc.uncertainty and set(sc.uncertainty) == {"cm_q"} and sc.duration_s == 3.0
    bag = tmp_path / "bag"
    with InProcessGraph(res["scenario"], domain_id, bag_dir=bag) as g:
        g.run(timeout_s=300)
    s, r = flight_signals(read_bag(bag)), run(sc)
    assert len(s["t_s"]) == len(r["t_s"]) == 300
    for k in ("nz_g", "alpha_rad", "elevator_cmd_rad", "state_elevator_rad"):
        np.testing.assert_allclose(s[k], r[k], rtol=1e-9, atol=0, err_msg=k)


def test_the_truth_odometry_is_the_true_pose_in_ros_conventions(sil_default):
    """/truth/odometry (nav_msgs/Odometry, issue 12 item 3) at every frame: position = the state's
    NED position, twist = body velocity and rates, and its orientation read the ROS way (the body
    frame in the NED frame, x y z w, ZYX Euler) gives the truth's bank, pitch and heading."""
    odo = {m.stamp_ns: m.msg for m in sil_default["msgs"]["/truth/odometry"]}
    truth = {m.stamp_ns: m.msg for m in sil_default["msgs"]["/truth/state"]}
    assert len(odo) == len(truth) >= 1600 and set(odo) == set(truth)
    for ns, o in odo.items():
        t = truth[ns]
        assert (o.header.frame_id, o.child_frame_id) == ("f16/ned", "f16/base_link_frd")
        p, q = o.pose.pose.position, o.pose.pose.orientation
        assert (p.x, p.y, p.z) == (t.state_north_m, t.state_east_m, t.state_down_m)
        v, w = o.twist.twist.linear, o.twist.twist.angular
        assert (v.x, v.y, v.z, w.x, w.y, w.z) == (t.state_u_mps, t.state_v_mps, t.state_w_mps, t.state_p_rps,
                                                  t.state_q_rps, t.state_r_rps)
        phi = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x ** 2 + q.y ** 2))
        theta = math.asin(max(-1.0, min(1.0, 2 * (q.w * q.y - q.z * q.x))))
        psi = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y ** 2 + q.z ** 2))
        assert abs(phi - t.phi_rad) < 1e-9 and abs(theta - t.theta_rad) < 1e-9, ns
        assert abs(math.remainder(psi - t.psi_rad, 2 * math.pi)) < 1e-9, ns
