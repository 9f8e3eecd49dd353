"""The AoA estimator in the nonlinear closed loop: 5 % Z-force model error, sensor noise and
biases (f16_plant.sensors defaults), vane faults injected mid-manoeuvre."""

import dataclasses
import math

import numpy as np
import pytest
from f16_sim.aoa_eval import FAULTS, aoa_metrics, manoeuvres, nominal_flights, with_fault
from f16_sim.metrics import step_metrics
from f16_sim.runner import run
from f16_sim.scenario import parse

from f16_fcs import load_schedule


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


@pytest.fixture(scope="module")
def pullup(gs):
    sc = manoeuvres()["pullup_1to5g"]
    return sc, run(sc, gs)


def test_estimate_through_a_vane_failure_in_the_pullup(gs, pullup):
    """10 deg vane bias step at 4 s in the 1 -> 5 g pull-up (Mach 0.58, alpha to 19 deg): the
    estimate's error over the run RMS <= 1.0 deg and peak <= 2.5 deg (design-reference 6.5); of the
    stretch goal 0.5 / 1.5 deg the peak is met (0.94 deg), the RMS is not (0.54 deg; 0.33 deg in
    the Mach 0.67 pull-up flown before, outside the aero database)."""
    sc, ref = pullup
    r = run(with_fault(sc, "bias"), gs)
    m = aoa_metrics(r, ref, 4.0)
    assert not r.aborted and m["alpha_max_deg"] > 10.0            # it is a real 5 g pull-up
    assert max(r["mach"]) <= 0.6                                  # inside the TP-1538 database
    assert m["est_rms_deg"] <= 1.0 and m["est_peak_deg"] <= 1.5, m
    assert m["used_peak_after_detection_deg"] <= 1.5, m


@pytest.mark.parametrize("kind", FAULTS)
def test_each_fault_is_detected_within_half_a_second(gs, pullup, kind):
    """Detection latency from the injection (4 s, during the g ramp); Nz transient at the
    switchover, against the same flight without fault, below 0.3 g."""
    sc, ref = pullup
    r = run(with_fault(sc, kind), gs)
    m = aoa_metrics(r, ref, 4.0)
    assert 0.0 < m["detection_latency_s"] <= 0.5, m
    assert m["nz_transient_g"] < 0.3, m


@pytest.mark.slow
def test_no_false_alarm_in_30_min_of_manoeuvring(gs):
    """45 flights of 40 s (doublets, 30 deg turns, 1 g pulses, three conditions, own seeds):
    the monitor never trips; the largest residual stays well below the 3 deg threshold."""
    flown, worst = 0.0, 0.0
    for sc in nominal_flights():
        r = run(sc, gs)
        m = aoa_metrics(r)
        assert not r.aborted and not m["false_alarm"], sc.name
        flown += r["t_s"][-1] + 0.01
        worst = max(worst, float(abs(r["aoa_residual_rad"][r["t_s"] > 0.5]).max()))
    assert flown >= 1799.0
    assert math.degrees(worst) < 1.5


def test_the_law_keeps_its_step_response_on_the_estimate(gs):
    """Vane dropout before a 0.5 g step at 15 000 ft / 500 ft/s: flying on the estimate, the step
    error at 5 s is within 0.01 g of the same flight on a healthy vane (measured -0.052 against
    -0.045 g; the law's own 5-s error is issue 11's, ``test_nz_step_error_at_5_s``) and the
    overshoot within 15 %."""
    sc = parse({"schema_version": 1, "name": "step_on_estimate", "duration_s": 9.0,
                "initial": {"altitude_m": 4572.0, "airspeed_mps": 152.4},
                "inputs": [{"channel": "nz_cmd_g", "kind": "step", "start_s": 2.0, "amplitude": 0.5}],
                "faults": [{"channel": "alpha_rad", "kind": "dropout", "start_s": 0.5}],
                "estimator": {"cz_scale": 1.05}})
    r = run(sc, gs)
    assert r["vane_failed"][-1] > 0
    m = step_metrics(r, 2.0, 0.5)
    healthy = step_metrics(run(dataclasses.replace(sc, faults=()), gs), 2.0, 0.5)
    assert abs(m["error_at_5s_g"] - healthy["error_at_5s_g"]) <= 0.01, (m, healthy)
    assert m["overshoot_pct"] <= 15.0, m


def test_the_recorded_vane_is_the_vane_after_a_fault(gs, pullup):
    """Issue 13: the run's (and f16-aoa-eval's plot's) 'vane' trace showed the alpha the law
    flew once the estimator took over. A stuck vane must record as stuck: after the fault its
    sample stays at the value it froze at while the truth and the alpha the law flies move."""
    sc, _ = pullup
    r = run(with_fault(sc, "stuck"), gs)
    t0 = next(f.start_s for f in with_fault(sc, "stuck").faults if f.kind == "stuck")
    after = r["t_s"] > t0 + 0.05
    vane, used, truth = (np.degrees(r[k][after]) for k in ("meas_alpha_rad", "alpha_used_rad", "alpha_rad"))
    assert np.ptp(vane) < 1e-9                                     # stuck: one value
    assert np.ptp(truth) > 5.0 and np.ptp(used) > 5.0              # the pull-up goes on
    assert np.max(np.abs(used - truth)) < 2.5                      # the law flies the estimate


@pytest.mark.parametrize("kind", ["stuck", "bias"])
def test_the_switchover_fades_the_last_good_difference(gs, pullup, kind):
    """Design-reference 6.4 / ``f16_estimator.estimator`` step 4: from the first frame off the vane
    (its residual over the suspect threshold, or the declaration, whichever comes first) the law's
    alpha is alpha_hat + D, D = vane - alpha_hat ``lookback_s`` before (the last value believed
    good), and D decays with ``fade_s``. Checked to 1e-9 rad and 1 % of the decay; removing the fade
    (issue 13: it passed the suite) leaves used - alpha_hat = 0. The 10 deg bias is off the vane 12
    frames before its declaration (the persistence time), the stuck vane at its declaration."""
    from f16_estimator.estimator import load_estimator_settings

    st = load_estimator_settings(**pullup[0].estimator)
    r = run(with_fault(pullup[0], kind), gs)
    k_fail = int(np.argmax(r["vane_failed"] > 0))
    over = np.abs(r["aoa_residual_rad"]) > st.monitor.suspect_threshold_rad
    over[r["t_s"] < 3.0] = False                                      # the filter's start-up
    k = min(k_fail, int(np.argmax(over))) if over.any() else k_fail
    assert (k < k_fail) == (kind == "bias")
    assert np.array_equal(r["alpha_used_rad"][:k], r["meas_alpha_rad"][:k])
    suspect = r["vane_suspect"] > 0                                   # recorded: on the estimate, undeclared
    assert np.array_equal(np.flatnonzero(suspect), np.arange(k, k_fail))
    d = r["alpha_used_rad"] - r["alpha_hat_rad"]
    last_good = (r["meas_alpha_rad"] - r["alpha_hat_rad"])[k - round(st.lookback_s / 0.01) - 1]
    assert abs(last_good) > math.radians(0.05)                       # a difference to fade
    assert d[k] == pytest.approx(last_good, abs=1e-9)
    n_fade = round(st.fade_s / 0.01)
    assert d[k + n_fade] / d[k] == pytest.approx(math.exp(-1.0), rel=0.01)


def test_the_model_aoa_alone_meets_the_peak_bound(gs, pullup):
    """After a vane failure the estimate rests on the model AoA at low frequency, so the model
    AoA by itself (5 % Z-force error, healthy vane) stays within check 13's 2.5 deg peak through
    the pull-up and the Nz steps (measured 1.52 / 1.48 deg). It needs the accelerometer moved to
    the CG: without the 4.57 m lever arm the pitch acceleration puts 3.5 / 4.8 deg into it
    (issue 13: ignoring the lever arm passed the suite; alpha_hat hardly shows it)."""
    runs = {"pullup": pullup[1], "nz_steps": run(manoeuvres()["nz_steps"], gs)}
    for name, r in runs.items():
        late = r["t_s"] > 1.0
        err = np.degrees(np.abs(r["alpha_model_rad"] - r["alpha_rad"]))[late]
        assert np.nanmax(err) <= 2.5, (name, np.nanmax(err))


def test_the_evaluation_flies_the_5_percent_model_error(pullup):
    """The evaluation's estimator scales the database's C_Z by 1.05 (design-reference 6.5: a 5 %
    model error), so for the measured Z force its model AoA reads about alpha / 1.05, 4.8 % low
    (measured 5.4 % over alpha > 10 deg in the healthy pull-up; 0.2 % without the error). Issue
    13: dropping the error passed the suite, and every accuracy result above would be optimistic."""
    _, r = pullup
    a = np.degrees(r["alpha_rad"])
    hi = (a > 10.0) & (r["t_s"] > 1.0)
    ratio = np.median((np.degrees(r["alpha_model_rad"][hi]) - a[hi]) / a[hi])
    assert -0.065 < ratio < -0.035, ratio
