"""The scheduled law on the nonlinear aircraft, with sensors and the 80 ms loop delay."""

import dataclasses

import numpy as np
import pytest
from f16_sim.metrics import level_reading_g, oscillation_growth, run_metrics, step_metrics
from f16_sim.runner import run
from f16_sim.scenario import load_scenario, parse

from f16_fcs import load_schedule
from f16_plant import nominal

RATE = nominal().elevator.rate_rad_s


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


def scenario(h, v, inputs, duration=12.0, **kw):
    d = {"schema_version": 1, "name": "t", "duration_s": duration,
         "initial": {"altitude_m": h, "airspeed_mps": v, "xcg": kw.pop("xcg", 0.30)}, "inputs": inputs}
    d.update(kw)
    return parse(d)


def test_nz_step_overshoot_and_rise(gs):
    """0.5 g step at 15 000 ft / 500 ft/s, sensor noise on: overshoot <= 15 %, rise (10-90 %)
    under 1 s (measured 0.7 %, 0.63 s)."""
    r = run(load_scenario("nz_step_15kft_500fps"), gs)
    m = step_metrics(r, 1.0, 0.5)
    assert not r.aborted
    assert m["overshoot_pct"] <= 15.0, m
    assert m["rise_time_s"] < 1.0, m


@pytest.mark.xfail(strict=True, reason="issue 11 open, measured 2026-12-17 with the trims at the "
                   "reference speed (the law the clearance analyses): -0.041 g; -0.045 g on 12-18 with Nz "
                   "from the trim reading (the cleared design's slow "
                   "command path, -0.054 g per g in the linear analysis, and an amplitude-dependent part). "
                   "0.001 g before, with the trims at the measured Mach, whose speed feedback left the "
                   "phugoid neutral")
def test_nz_step_error_at_5_s(gs):
    """0.5 g step at 15 000 ft / 500 ft/s, sensor noise on: error <= 0.01 g 5 s after the step
    (mean over 0.1 s)."""
    m = step_metrics(run(load_scenario("nz_step_15kft_500fps"), gs), 1.0, 0.5)
    assert abs(m["error_at_5s_g"]) <= 0.01, m


def test_the_stick_free_phugoid_decays_at_the_cleared_rate(gs):
    """Clear what flies (issue 11): after a 0.2 g, 3 s pulse at 15 000 ft / 500 ft/s, stick free,
    the speed oscillation decays at least as fast as the clearance's stability requirement
    allows (every pole real part <= -0.005 1/s): its peak-to-peak over 500-600 s is at most
    exp(-0.005 x 490 s) = 0.086 of that over 10-100 s. Measured 0.82 / 15.2 m/s = 0.054 (the
    slowest cleared pole, the command generator's slow pair, is at -0.0065 1/s; with the trims
    held at the reference speed at any speed, 0.55 / 11.8 = 0.046). With the trims interpolated
    at the measured Mach, a speed feedback the clearance did not see, 15.0 / 23.7 = 0.63 (the
    linearised slow pair at +0.0007 1/s)."""
    sc = scenario(4572.0, 152.4, [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 1.0,
                                   "amplitude": 0.2, "duration_s": 3.0}], duration=600.0,
                  sensors={"noise": False})
    r = run(sc, gs)
    t, v = r["t_s"], r["vt_mps"]
    early, late = np.ptp(v[(t >= 10.0) & (t < 100.0)]), np.ptp(v[(t >= 500.0) & (t < 600.0)])
    assert not r.aborted
    assert early > 5.0                      # the pulse did excite the phugoid band
    assert late / early <= np.exp(-0.005 * 490.0), (early, late)


def test_hands_off_the_aircraft_holds_its_trim(gs):
    """No input for 120 s at 8 177 m, M 0.50, xcg 0.317, W 1.148 (sweep point #3; trim alpha
    8.2 deg, the accelerometer reads 0.987 g in the level trim): the speed stays within 2 m/s and
    the altitude within 30 m of the trim (measured 2026-12-18: -0.6 m/s, +4 m). With the law's
    Nz measured from 1.0 instead of the trim reading the integral wound the 0.013 g in: -12.6 m/s
    and +74 m in 120 s (-13.5 m/s and -437 m in 600 s; at 6 208 m, M 0.34, 106 -> 62 m/s)."""
    from f16_plant.atmosphere import isa1976

    sc = parse({"schema_version": 1, "name": "hands_off", "duration_s": 120.0,
                "initial": {"altitude_m": 8176.6, "airspeed_mps": 0.5011 * float(isa1976(8176.6)[3]),
                            "xcg": 0.317, "weight_factor": 1.1478},
                "inputs": [], "sensors": {"noise": False}})
    r = run(sc, gs)
    assert not r.aborted
    v, h = r["vt_mps"], r["alt_m"]
    assert r.trim["nz_g"] == pytest.approx(0.987, abs=0.001)
    assert np.max(np.abs(v - v[0])) <= 2.0 and np.max(np.abs(h - h[0])) <= 30.0, (v[-1] - v[0], h[-1] - h[0])


def test_speed_sweep_stick_free(gs):
    """Throttle ramp at 3 km from 120 m/s, stick free: |Nz - 1| < 0.2 g, no growing
    oscillation, and no transient above 0.05 g (Nz high-passed by a 2 s moving average) within
    1.5 s of each Mach node of the schedule crossed. With the designed speed stability the
    aircraft climbs as well as accelerates (the speed term asks 0.066 g per 100 m/s)."""
    r = run(load_scenario("speed_sweep_3km"), gs)
    assert not r.aborted
    t, nz, mach = r["t_s"], r["nz_g"], r["mach"]
    assert np.max(np.abs(nz[t > 2] - 1.0)) < 0.2
    assert oscillation_growth(nz, 0.01) <= 1.5
    k = 200
    hp = nz - np.convolve(nz, np.ones(k) / k, mode="same")
    crossed = [m for m in gs.breakpoints["mach"] if mach.min() < m < mach.max()]
    assert crossed, "the sweep must cross a Mach node"
    for node in crossed:
        tc = t[np.argmax(mach >= node)]
        win = (t > tc - 1.5) & (t < tc + 1.5) & (t > 2) & (t < t[-1] - 2)
        assert np.max(np.abs(hp[win])) < 0.05, node


@pytest.mark.parametrize("name", ["pullup_5g_low_qbar", "pullup_5g_high_qbar"])
def test_5g_pullup(gs, name):
    """4 g command for 3 s: peak 4.5-5.6 g; the 60 deg/s rate limit acts for under 0.3 s at a
    time; 2-4 s after the release (at 4 s) Nz is within 0.3 g of 1 g (no wound-up integral) and
    does not oscillate (no limit cycle: below 0.02 g RMS once a 2 s average is taken out). Later,
    at low qbar, Nz drifts up to 0.18 g above 1 g as the speed bled in the pull (180 -> 96 m/s)
    puts the aircraft on the back side of the drag curve (issue 11: the release tails)."""
    r = run(load_scenario(name), gs)
    m = run_metrics(r, RATE)
    assert not r.aborted
    assert 4.5 <= m["nz_max_g"] <= 5.6, m
    assert m["elevator_rate_limited_longest_s"] < 0.3, m
    t, nz = r["t_s"], r["nz_g"]
    assert np.max(np.abs(nz[(t > 6.0) & (t < 8.0)] - 1.0)) < 0.3
    assert np.min(nz[t > 4.0]) > 0.0
    # no limit cycle: what a 2 s moving average leaves of Nz over the last 3 s is below 0.02 g
    # RMS (a limit cycle of the rate-limited elevator is 0.1 g and more), or it does not grow
    hp = nz - np.convolve(nz, np.ones(200) / 200, mode="same")
    late = (t > t[-1] - 4.0) & (t < t[-1] - 1.0)
    assert np.sqrt(np.mean(hp[late] ** 2)) < 0.02 or oscillation_growth(nz[t > 5.0], 0.01) <= 1.2


@pytest.mark.parametrize("name", [
    "pullup_5g_low_qbar",
    pytest.param("pullup_5g_high_qbar", marks=pytest.mark.xfail(
        strict=True, reason="issue 11 open, measured 2026-12-18: 0.091 g (0.090 g on 12-17), 8 s after "
        "the release, in a 41-deg zoom climb bleeding 5.9 m/s^2 (0.112 g with the trims at the measured "
        "Mach)"))])
def test_5g_pullup_release_meets_the_requirement(gs, name):
    """Issue 11 item 5: Nz within 0.05 g of the command from 3 s after the release (at 4 s) to the
    scenario's end at 12 s (low qbar measured 0.046 g from the trim reading, 2026-12-18; 0.062 g
    with the trims at the measured Mach, 2026-12-17). The window is finite: flown on, the 1-g
    command held in the 50-60 deg climb bleeds the speed and the error grows (-0.066 g at 13 s,
    -0.30 g at 15 s at 70 m/s; README, "The release windows are finite")."""
    r = run(load_scenario(name), gs)
    t, nz, cmd = r["t_s"], r["nz_g"], level_reading_g(r) + r["nz_cmd_limited_g"]
    after = t > 7.0
    assert np.max(np.abs(nz[after] - cmd[after])) <= 0.05


@pytest.mark.parametrize("name", ["nz_step_aft_cg", "nz_step_heavy"])
def test_off_nominal_cg_and_weight_fly_stable(gs, name):
    """Aft CG 0.38 (open-loop unstable) and +20 % weight with the scheduled gains: no
    divergence, no growing oscillation."""
    r = run(load_scenario(name), gs)
    assert not r.aborted
    assert oscillation_growth(r["nz_g"], 0.01) <= 1.2


@pytest.mark.xfail(strict=True, reason="issue 11 open, measured 2026-12-17 with the trims at the reference "
                   "speed: aft CG -0.039 g, +20 % weight -0.051 g (2026-12-18, Nz from the trim "
                   "reading: -0.042 / -0.056 g) (-0.008 / -0.003 g with the trims at the "
                   "measured Mach, whose speed feedback the clearance did not see)")
@pytest.mark.parametrize("name", ["nz_step_aft_cg", "nz_step_heavy"])
def test_off_nominal_step_error_at_5_s_meets_the_requirement(gs, name):
    """Issue 11 item 7: |Nz - command| <= 0.02 g 5 s after a feasible step."""
    m = step_metrics(run(load_scenario(name), gs), 1.0, 0.5)
    assert abs(m["error_at_5s_g"]) <= 0.02, m


def test_vane_dropout_is_rejected(gs):
    """A 0.5 s AoA-vane dropout (NaN) during a 0.3 g step: the fault bit is raised for those 50
    frames, the law holds the last good alpha, and Nz stays within 0.01 g of the same flight
    without the dropout (measured 0.0019 g)."""
    inputs = [{"channel": "nz_cmd_g", "kind": "step", "start_s": 1.0, "amplitude": 0.3}]
    sc = scenario(4572.0, 152.4, inputs,
                  faults=[{"channel": "alpha_rad", "kind": "dropout", "start_s": 3.0, "duration_s": 0.5}])
    r, clean = run(sc, gs), run(scenario(4572.0, 152.4, inputs), gs)
    assert not r.aborted
    assert np.all(np.isfinite(r["elevator_cmd_rad"]))
    bad = r["input_faults"] > 0
    assert 45 <= np.count_nonzero(bad) <= 55                  # 0.5 s at 100 Hz
    assert np.max(np.abs(r["nz_g"] - clean["nz_g"])) <= 0.01


def test_runs_are_reproducible(gs):
    sc = load_scenario("nz_step_15kft_500fps")
    a, b = run(sc, gs), run(sc, gs)
    assert np.array_equal(a["nz_g"], b["nz_g"])
    c = run(dataclasses.replace(sc, seed=5), gs)
    assert not np.array_equal(a["meas_q_rps"], c["meas_q_rps"])


def test_climb_through_cells_on_the_autothrottle(gs):
    """Climb from 5 000 ft on the autothrottle (180 m/s): it passes the 10 000 and 20 000 ft
    schedule nodes, the speed stays within 5 m/s of the reference, and Nz (high-passed by a 2 s
    moving average) moves by less than 0.05 g within 1.5 s of each node."""
    r = run(load_scenario("climb_through_cells"), gs)
    assert not r.aborted
    t, nz, alt = r["t_s"], r["nz_g"], r["alt_m"]
    assert np.max(np.abs(r["vt_mps"][t > 10] - 180.0)) < 5.0
    hp = nz - np.convolve(nz, np.ones(200) / 200, mode="same")
    whole = (t >= t[0] + 1.0) & (t <= t[-1] - 1.0)      # where the 2 s average has its whole window
    for node in (3048.0, 6096.0):
        assert alt.max() > node, node
        tc = t[np.argmax(alt >= node)]
        near = (t > tc - 1.5) & (t < tc + 1.5)
        assert np.all(whole[near]), f"node {node} crossed at {tc:.1f} s, too near the end for the average"
        assert np.max(np.abs(hp[near])) < 0.05, node


def test_a_scenario_transport_loss_holds_the_law_offline(gs):
    """A scenario's transport fault flies offline (issue 12: the same link as the graph): the IMU
    lost from 1.0 to 1.5 s; its newest sample (measured 0.975 s) is older than the 60 ms input age
    from the 1.04 s frame, so the law holds its command on the 46 frames 1.04-1.49 s and re-engages."""
    sc = scenario(4572.0, 152.4, [{"channel": "nz_cmd_g", "kind": "step", "start_s": 0.5, "amplitude": 0.3}],
                  duration_s=3.0, transport={"loss": {"topics": ["/sensors/imu"], "probability": 1.0,
                                                      "start_s": 1.0, "end_s": 1.5}})
    r = run(sc, gs)
    t, fs = r["t_s"], r["failsafe"] > 0
    assert run_metrics(r, RATE)["failsafe_frames"] == 46
    assert t[fs][0] == pytest.approx(1.04, abs=1e-9) and t[fs][-1] == pytest.approx(1.49, abs=1e-9)
    assert np.ptp(r["elevator_cmd_rad"][fs]) == 0.0                 # held
    assert not fs[t > 1.5].any()                                      # re-engaged
