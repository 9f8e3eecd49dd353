"""The mode logic the runner and the controller node share (``f16_fcs.supervisor``): engage at
the trim, failsafe hold of the last command, bumpless re-engage, the AoA source."""

import math

import numpy as np
import pytest
from f16_fcs.fcs import FlightControlSystem, PilotInput
from f16_fcs.supervisor import Supervisor
from f16_plant.sensors import IS
from f16_plant.simulation import PlantSimulation

from f16_fcs import load_schedule


@pytest.fixture(scope="module")
def flight():
    gs = load_schedule()
    sim = PlantSimulation(altitude_m=4572.0, airspeed_mps=152.4, dt_s=0.005, frame_s=0.01, seed=1,
                          noise=False)
    return gs, sim


def _sup(gs, sim, use_estimator=False):
    tr = sim.trim
    fcs = FlightControlSystem(gs)
    return fcs, Supervisor(fcs, trim_elevator_rad=tr.elevator_rad, trim_throttle=tr.throttle,
                           use_estimator=use_estimator)


def test_the_first_frame_engages_at_the_trim_like_a_direct_fcs(flight):
    gs, sim = flight
    s = sim.sensors.sample()
    _, sup = _sup(gs, sim)
    ref = FlightControlSystem(gs)
    ref.engage(s, elevator_rad=sim.trim.elevator_rad, throttle=sim.trim.throttle)
    pilot = PilotInput(nz_cmd_g=0.3, throttle=sim.trim.throttle)
    out = sup.frame(0.0, s, [], pilot)
    assert out.failsafe == "" and not out.reengaged and sup.engaged
    np.testing.assert_array_equal(out.command, ref.step(s, pilot))
    assert out.record[3] == out.command[1]


def test_a_lost_input_holds_the_last_command_and_the_return_reengages_bumplessly(flight):
    gs, sim = flight
    s = sim.sensors.sample()
    _, sup = _sup(gs, sim)
    pilot = PilotInput(nz_cmd_g=1.0, throttle=sim.trim.throttle)
    held = None
    for k in range(150):                        # the law pulls (sample frozen): elevator off trim
        held = sup.frame(0.01 * k, s, [], pilot).command
    assert abs(held[1] - sim.trim.elevator_rad) > math.radians(2.0)
    lost = sup.frame(1.5, s, ["/sensors/imu"], pilot)
    assert lost.command == held and lost.record is None and not sup.engaged
    assert lost.failsafe == "failsafe hold: no valid input from ['/sensors/imu']"
    assert sup.frame(1.51, s, ["/sensors/imu"], pilot).command == held
    back = sup.frame(1.52, s, [], pilot)
    assert back.reengaged and back.failsafe == "" and sup.engaged
    # bumpless: the law engages on the held elevator; one frame of the 60 deg/s rate limit at most
    assert abs(back.command[1] - held[1]) <= math.radians(60.0) * 0.01 + 1e-12
    assert back.command[0] == pytest.approx(held[0], abs=1e-12)


def test_before_any_command_a_lost_input_holds_the_trim(flight):
    gs, sim = flight
    _, sup = _sup(gs, sim)
    out = sup.frame(0.0, sim.sensors.sample(), ["/estimator/aoa"], PilotInput())
    assert out.command == [sim.trim.throttle, sim.trim.elevator_rad, 0.0, 0.0]


def test_an_engage_the_fcs_refuses_counts_as_a_lost_input(flight):
    gs, sim = flight
    s = sim.sensors.sample().copy()
    s[IS["q_rps"]] = math.nan                   # never a valid value yet
    _, sup = _sup(gs, sim)
    out = sup.frame(0.0, s, [], PilotInput())
    assert "cannot engage: no valid value yet for ['q_rps']" in out.failsafe and not sup.engaged


def test_with_the_estimator_the_law_flies_its_aoa(flight):
    gs, sim = flight
    s = sim.sensors.sample()
    _, sup = _sup(gs, sim, use_estimator=True)
    ref = FlightControlSystem(gs)
    ref.engage(s, elevator_rad=sim.trim.elevator_rad, throttle=sim.trim.throttle)
    pilot = PilotInput(throttle=sim.trim.throttle)
    a = float(s[IS["alpha_rad"]]) + math.radians(2.0)
    out = sup.frame(0.0, s, [], pilot, alpha_used_rad=a)
    s2 = s.copy()
    s2[IS["alpha_rad"]] = a
    np.testing.assert_array_equal(out.command, ref.step(s2, pilot))
    assert s[IS["alpha_rad"]] != a                # the caller's sample is not modified


def test_pilot_input_from_message_values():
    p = PilotInput.from_values({"nz_cmd_g": 0.5, "throttle": 0.3, "autothrottle": 1.0})
    assert (p.nz_cmd_g, p.throttle, p.autothrottle, p.stick_force_n, p.roll_rate_cmd_rps) == (0.5, 0.3, True,
                                                                                              None, 0.0)
    with pytest.raises(ValueError, match=r"not finite: \['throttle'\]"):
        PilotInput.from_values({"nz_cmd_g": 0.5, "throttle": math.nan})
    with pytest.raises(ValueError, match="no nz_cmd_g"):
        PilotInput.from_values({"throttle": 0.3})


def test_with_the_estimator_only_the_vanes_are_not_a_lost_input():
    from f16_fcs.supervisor import VANES, lost_inputs
    from f16_plant.topic_contract import SENSOR

    assert VANES in SENSOR                                   # the contract's name
    stale = ["/sensors/vanes", "/sensors/imu"]
    assert lost_inputs(stale, use_estimator=True) == ["/sensors/imu"]
    assert lost_inputs(stale, use_estimator=False) == stale
