"""AoA and g protection on the nonlinear aircraft (issue 11): full aft stick at low speed and a
4 g banked turn entered at low energy (the speed decays through the turn) at three altitudes
keep alpha within 2 deg of the 25 deg limit, with no departure."""

import math

import numpy as np
import pytest
from f16_fcs.fcs import load_fcs_config
from f16_sim.runner import run
from f16_sim.scenario import parse

from f16_fcs import load_schedule

ALPHA_LIMIT_DEG = math.degrees(load_fcs_config().protection.alpha_limit_rad)


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


def fly(gs, h, v, inputs, duration):
    sc = parse({"schema_version": 1, "name": "protection", "duration_s": duration,
                "initial": {"altitude_m": h, "airspeed_mps": v, "xcg": 0.30}, "inputs": inputs,
                "sensors": {"seed": 3}})
    r = run(sc, gs)
    assert not r.aborted, r.aborted
    return r


def test_the_limit_is_25_deg():
    assert ALPHA_LIMIT_DEG == pytest.approx(25.0, abs=0.01)


@pytest.mark.parametrize(("h", "v"), [(1524.0, 90.0), (6096.0, 110.0), (9144.0, 140.0)])
def test_full_aft_stick_at_low_speed_holds_the_aoa_limit(gs, h, v):
    """An 8 g command (full aft stick) from a slow 1-g trim: alpha peaks at most 2 deg above the
    limit, the AoA limiter is what acts, and Nz never exceeds what the aircraft makes there."""
    r = fly(gs, h, v, [{"channel": "nz_cmd_g", "kind": "step", "start_s": 1.0, "amplitude": 8.0}], 10.0)
    alpha = np.degrees(r["alpha_rad"])
    assert alpha.max() <= ALPHA_LIMIT_DEG + 2.0
    assert alpha.max() >= ALPHA_LIMIT_DEG - 3.0          # the pull does reach the limit
    assert np.any(r["protection_active"].astype(int) & 1)
    assert r["nz_g"].max() < 4.0


@pytest.mark.parametrize(("h", "v"), [(1524.0, 130.0), (6096.0, 150.0), (9144.0, 170.0)])
def test_low_energy_4g_banked_turn_keeps_alpha_and_recovers(gs, h, v):
    """Roll to about 75 deg of bank, pull a 4 g command for 8 s while the speed bleeds, roll
    back out: alpha within limit + 2 deg throughout, |beta| <= 5 deg, and after the roll-out the
    bank comes back within 5 deg of wings level (the command) and stays there."""
    roll = {"channel": "roll_rate_cmd_rps", "kind": "pulse", "duration_s": 2.2}
    inputs = [roll | {"start_s": 1.0, "amplitude": 0.6},
              {"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.5, "duration_s": 8.0, "amplitude": 3.0},
              roll | {"start_s": 10.0, "amplitude": -0.6}]
    r = fly(gs, h, v, inputs, 25.0)
    t = r["t_s"]
    assert r["vt_mps"][t > 9].min() < v - 15.0                       # it is a low-energy turn
    assert np.degrees(r["alpha_rad"]).max() <= ALPHA_LIMIT_DEG + 2.0
    assert np.degrees(np.abs(r["beta_rad"])).max() <= 5.0
    assert np.degrees(np.abs(r["phi_rad"][t > 18])).max() <= 5.0


def test_a_pull_through_the_vertical_does_not_fight_the_bank(gs):
    """Full aft stick at 3 183 m, M 0.579, aft-light CG (sweep point #19): the aircraft loops
    through the vertical, where the Euler bank flips by 180 deg. The bank hold rests above 60 deg
    of pitch, so no aileron is spent on that flip: |beta| stays within 5 deg (measured 9.4 deg with
    the leveller active, 0.8 deg without) and the aileron never reaches its stop."""
    from f16_plant.atmosphere import isa1976

    v = 0.5788 * float(isa1976(3182.9)[3])
    sc = parse({"schema_version": 1, "name": "loop", "duration_s": 10.0,
                "initial": {"altitude_m": 3182.9, "airspeed_mps": v, "xcg": 0.2531, "weight_factor": 0.9893},
                "inputs": [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0, "duration_s": 8.0,
                            "amplitude": 8.0}], "sensors": {"noise": False}})
    r = run(sc, gs)
    assert not r.aborted, r.aborted
    assert np.degrees(np.abs(np.unwrap(r["phi_rad"]))).max() > 90.0          # it went through the vertical
    assert np.degrees(np.abs(r["beta_rad"])).max() <= 5.0
    lim = load_fcs_config().lateral.aileron_limit_rad
    assert np.abs(r["aileron_cmd_rad"]).max() < lim - 1e-6
