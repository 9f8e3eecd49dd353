"""Managed (lifecycle) nodes (issue 12, item 8): a node does nothing until it is configured and
activated; a failed configure says why; cleanup removes what configure made; deactivating a node
of the lockstep loop mid-flight stops sim time and the flight goes on to the same bits once it
is active again. The multi-process bring-up over the change_state services is the one every
``f16-sil`` flight uses (``tests/test_ros_launcher.py``)."""

from __future__ import annotations

import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

import rclpy  # noqa: E402
from f16_bringup.bag import flight_signals, read_bag  # noqa: E402
from f16_bringup.graph import InProcessGraph  # noqa: E402
from f16_bringup.lifecycle import ACTIVATION_ORDER, ordered  # noqa: E402
from f16_nodes.controller_node import ControllerNode  # noqa: E402
from f16_nodes.node_util import network_safe_env  # noqa: E402
from f16_nodes.topics import COMMAND  # noqa: E402
from f16_sim.runner import run  # noqa: E402
from f16_sim.scenario import load_scenario  # noqa: E402
from rclpy.lifecycle import TransitionCallbackReturn  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402


@pytest.fixture
def ctx(domain_id):
    network_safe_env()
    c = rclpy.Context()
    rclpy.init(context=c, domain_id=domain_id)
    yield c
    rclpy.shutdown(context=c)


def test_the_plant_is_activated_last():
    assert ordered(["plant", "estimator", "recorder", "controller", "scenario"]) == list(ACTIVATION_ORDER)
    assert ordered(["plant", "extra", "controller"]) == ["controller", "extra", "plant"]


def test_a_node_acts_only_once_configured_and_active(ctx, tmp_path):
    """Unconfigured: no publisher; a bad schedule file fails configure with the file named and
    leaves nothing behind; a good configure creates the command publisher, cleanup removes it,
    and the node configures again (its parameters kept)."""
    bad = ControllerNode(context=ctx, parameter_overrides=[
        Parameter("autostart", value=False), Parameter("schedule_file", value=str(tmp_path / "none.yaml"))])
    good = ControllerNode(context=ctx, namespace="/ok",
                          parameter_overrides=[Parameter("autostart", value=False)])
    try:
        assert bad.lifecycle_state() == good.lifecycle_state() == "unconfigured"
        assert good.count_publishers(COMMAND.lstrip("/")) == 0
        assert bad.trigger_configure() == TransitionCallbackReturn.FAILURE
        assert "none.yaml" in bad.start_error and bad.lifecycle_state() == "unconfigured"
        assert bad.count_publishers("/fcs/actuator_cmd") == 0 and bad.finished
        assert good.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert good.lifecycle_state() == "inactive" and not good.active
        assert good.count_publishers("/ok/fcs/actuator_cmd") == 1
        assert good.trigger_cleanup() == TransitionCallbackReturn.SUCCESS
        assert good.lifecycle_state() == "unconfigured"
        assert good.count_publishers("/ok/fcs/actuator_cmd") == 0
        assert good.trigger_configure() == TransitionCallbackReturn.SUCCESS
        assert good.trigger_activate() == TransitionCallbackReturn.SUCCESS
        assert good.active and good.lifecycle_state() == "active"
    finally:
        bad.destroy_node()
        good.destroy_node()


@pytest.mark.slow
def test_deactivating_a_loop_node_holds_sim_time_and_the_flight_keeps_its_bits(tmp_path, domain_id):
    """Lockstep: the controller deactivated at 4 s, the plant at 8 s: while either is inactive
    for 0.5 s of wall time no sim time passes; activated again, the flight goes on and equals
    the offline runner bit for bit (the pause is invisible in the result)."""
    bag = tmp_path / "bag"
    with InProcessGraph("sil_default", domain_id, bag_dir=bag) as g:
        for name, at_s in (("controller", 4.0), ("plant", 8.0)):
            g.spin_until(lambda t=at_s: g.flight_time_s() >= t, timeout_s=300)
            node = g.nodes[name]
            assert node.trigger_deactivate() == TransitionCallbackReturn.SUCCESS
            t_sim, end = g.flight_time_s(), time.monotonic() + 0.5
            while time.monotonic() < end:
                g.executor.spin_once(timeout_sec=0.02)
            assert g.flight_time_s() <= t_sim + 0.011, name   # at most the frame in flight
            held = g.flight_time_s()
            end = time.monotonic() + 0.3
            while time.monotonic() < end:
                g.executor.spin_once(timeout_sec=0.02)
            assert g.flight_time_s() == held, name
            assert node.trigger_activate() == TransitionCallbackReturn.SUCCESS
        g.run(timeout_s=600)
    sig, r = flight_signals(read_bag(bag)), run(load_scenario("sil_default"))
    assert len(sig["t_s"]) == 1600
    for k in ("nz_g", "elevator_cmd_rad", "alpha_used_rad", "throttle_cmd"):
        np.testing.assert_allclose(sig[k], r[k], rtol=1e-9, atol=0, err_msg=k)


@pytest.mark.slow
def test_f16_sil_reports_a_node_that_refuses_to_configure(tmp_path, domain_id):
    """The launcher's bring-up over the change_state services: a controller whose configure
    fails (gain_scale out of its declared range) ends the launch before the plant starts, and
    the error names the node and the parameter; the plant never trimmed (no flight)."""
    from f16_bringup.launcher import SilLaunch, fly

    lc = SilLaunch("sil_default", tmp_path / "sil", domain_id=domain_id,
                   params={"controller": {"gain_scale": 1000.0}})
    res = fly(lc, progress=False, timeout_s=120)
    assert "controller" in res["error"] and "gain_scale" in res["error"], res["error"]
    assert res["exit"]["controller"] == 2
    plant_log = (tmp_path / "sil" / "logs" / "plant.log").read_text()
    assert "trimmed" not in plant_log, plant_log      # the flight never started
