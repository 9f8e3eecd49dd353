"""/plant/inject and the plant's fault parameters go through the strict models: each value the
issue found silently accepted is refused by name; a good message applies."""

import math
import re

import pytest

pytest.importorskip("rclpy")
from f16_nodes.injection import TRANSPORT_FAULTS, parse_faults, parse_injection, transport_settings
from f16_plant.loading import InputError

DEFAULTS = {k: v for k, (v, _) in TRANSPORT_FAULTS.items()}


def test_a_good_injection_applies():
    faults, rf = parse_injection(
        "{faults: [{channel: alpha_rad, kind: bias, start_s: 1.0, value: 0.05}],"
        " loss: {topics: [/sensors/imu], probability: 0.5, start_s: 1.0, end_s: 2.0},"
        " delay: {topics: [/sensors/air_data], extra_s: 0.03, start_s: 0.5, end_s: 3.0}}", (), DEFAULTS)
    assert [(f.channel, f.kind, f.start_s, f.duration_s, f.value) for f in faults] == [
        ("alpha_rad", "bias", 1.0, math.inf, 0.05)]
    assert rf["loss_topics"] == "/sensors/imu" and rf["loss_probability"] == 0.5
    assert (rf["loss_start_s"], rf["loss_end_s"]) == (1.0, 2.0)
    assert rf["delay_topics"] == "/sensors/air_data" and rf["delay_extra_s"] == 0.03
    _, rf2 = parse_injection("{delay: {topics: [], extra_s: 0.0}}", faults, rf)
    assert rf2["loss_probability"] == 0.5 and rf2["delay_topics"] == ""   # only the given block changes


@pytest.mark.parametrize(("text", "message"), [
    ("{loss: {topics: [/sensors/imu], probability: .nan}}", "'loss.probability' = nan"),
    ("{loss: {topics: [/sensors/imu], probability: 5.0}}",
     "'loss.probability' = 5.0: Input should be less than or equal to 1"),
    ("{loss: {topics: [/sensors/imu], probability: 1.0, start_s: 3.0, end_s: 2.0}}",
     "'loss': start_s (3.0) must be before end_s (2.0)"),
    ("{delay: {topics: [/sensors/air_data], extra_s: -0.1}}", "'delay.extra_s' = -0.1"),
    ("{delay: {topics: [/sensors/air_data], extra_s: 1.0e9}}",
     "'delay.extra_s' = 1000000000.0: Input should be less than or equal to 1"),
    ("{delay: {topics: [/sensors/airdata], extra_s: 0.1}}", "unknown sensor topic(s) ['/sensors/airdata']"),
    ("{los: {topics: [/sensors/imu]}}", "unknown key 'los' (allowed: delay, faults, loss)"),
    ("{faults: [{channel: alpha_rad, kind: bias, start_s: 1.0, valeu: 0.1}]}",
     "unknown key 'faults[0].valeu'"),
    ("{loss: {topics: /sensors/imu}}", "'loss.topics' = '/sensors/imu': Input should be a valid list"),
    ("{loss: [1, 2", "/plant/inject: not valid YAML"),
    ("[1, 2]", "/plant/inject: [1, 2]: Input should be a valid dictionary"),
])
def test_bad_injections_are_refused_by_name(text, message):
    with pytest.raises(InputError, match=re.escape(message)):
        parse_injection(text, (), DEFAULTS)


def test_plant_parameters_are_checked_by_the_same_models():
    assert transport_settings(dict(DEFAULTS)) == DEFAULTS
    with pytest.raises(InputError, match=re.escape("'probability' = 2.0")):
        transport_settings(DEFAULTS | {"loss_topics": "/sensors/imu", "loss_probability": 2.0})
    with pytest.raises(InputError, match=re.escape("unknown sensor topic(s) ['/imu']")):
        transport_settings(DEFAULTS | {"delay_topics": "/imu"})
    with pytest.raises(InputError, match=re.escape("parameter faults[0]: 'duration_s' = -1.0")):
        parse_faults("[{channel: q_rps, kind: dropout, start_s: 1.0, duration_s: -1.0}]")


def test_scenario_faults_survive_the_injection_message():
    """The scenario node sends a scenario's faults to the plant as /plant/inject YAML; the plant's
    strict parser gives back exactly the scenario's faults (every shipped scenario)."""
    from f16_nodes.scenario_node import fault_injection
    from f16_sim.scenario import load_scenario, shipped

    defaults = {k: v for k, (v, _) in TRANSPORT_FAULTS.items()}
    flown = [n for n in shipped() if load_scenario(n).faults]
    assert flown
    for n in flown:
        sc = load_scenario(n)
        assert parse_injection(fault_injection(sc), (), defaults)[0] == sc.faults, n
