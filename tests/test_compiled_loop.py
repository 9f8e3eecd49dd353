"""The compiled closed loop (``f16_sim.compiled_loop``, issue 14 item 5) flies the same bits as the
Python path of the runner: every recorded signal, the abort message and the plant's status bits,
compared with ``np.array_equal`` (no tolerance: the claim is bit-identity)."""

from __future__ import annotations

import logging

import numpy as np
import pytest
from f16_sim.runner import run
from f16_sim.scenario import load_scenario, parse, shipped

from f16_sim import compiled_loop


def _same(sc, schedule=None) -> tuple:
    a = run(sc, schedule, compiled=False)
    b = run(sc, schedule, compiled=True)
    assert set(a.signals) == set(b.signals)
    differ = [k for k in a.signals if not np.array_equal(a[k], b[k], equal_nan=True)]
    return a, b, differ


def _scenario(name: str, duration: float, inputs: list, **extra):
    return parse({"schema_version": 1, "name": name, "duration_s": duration,
                  "initial": {"altitude_m": 4572.0, "airspeed_mps": 152.4}, "inputs": inputs, **extra})


SHORT = ["nz_step_15kft_500fps", "nz_step_40kft_m060", "pullup_5g_low_qbar"]


@pytest.mark.parametrize("name", SHORT)
def test_compiled_loop_equals_the_python_path_bit_for_bit(name, caplog):
    """Three shipped scenarios (one sets a schedule out-of-range bit and logs it: the event path)."""
    sc = load_scenario(name)
    assert compiled_loop.eligible(sc)
    with caplog.at_level(logging.WARNING, logger="f16_fcs"):
        a, b, differ = _same(sc)
    assert differ == []
    assert (a.aborted, a.plant_flags, len(a["t_s"])) == (b.aborted, b.plant_flags, len(b["t_s"]))


@pytest.mark.slow
def test_every_shipped_scenario_it_flies_equals_the_python_path():
    flown = 0
    for path in shipped():
        sc = load_scenario(path)
        if not compiled_loop.eligible(sc):
            continue
        a, b, differ = _same(sc)
        assert differ == [], f"{path}: {differ[:5]}"
        assert a.aborted == b.aborted and a.plant_flags == b.plant_flags
        flown += 1
    assert flown == len(shipped())


def test_stick_force_autothrottle_gain_hook_and_dispersion_fly_the_same_bits():
    """Stick force (not the Nz channel), the autothrottle switched on mid-flight to a set speed,
    the loop-gain and delay test hooks, a model dispersion and sensor noise with a seed."""
    sc = _scenario("features", 6.0, [{"channel": "stick_force_n", "kind": "pulse", "start_s": 0.5,
                                      "duration_s": 2.0, "amplitude": 40.0},
                                     {"channel": "roll_rate_cmd_rps", "kind": "doublet", "start_s": 1.0,
                                      "duration_s": 0.5, "amplitude": 0.3}],
                   autothrottle={"on_s": 1.0, "speed_ref_mps": 150.0},
                   test={"gain_scale": 1.6, "extra_delay_s": 0.02},
                   uncertainty={"cm_q": 1.1, "delay_s": 0.01}, sensors={"seed": 5})
    a, b, differ = _same(sc)
    assert differ == []
    assert np.nanmax(a["autothrottle_on"]) == 1.0 and np.ptp(a["throttle_cmd"]) > 0.01


def test_a_long_added_delay_flies_the_same_bits():
    """0.7 s of added elevator delay (beyond the 0.63 s the delay-margin test flies): about 75
    commands in transport at once."""
    sc = _scenario("delay", 3.0, [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 0.2, "duration_s": 1.0,
                                   "amplitude": 0.5}], test={"extra_delay_s": 0.7})
    a, b, differ = _same(sc)
    assert differ == []


def test_an_envelope_abort_stops_both_paths_at_the_same_step_with_the_same_message():
    """Aft CG (0.38, unstable) with the feedback at 1 % (gain hook 0.01): alpha diverges past the
    database's 90 deg at about 13 s (measured 13.19 s) and the flight stops there."""
    sc = parse({"schema_version": 1, "name": "abort", "duration_s": 20.0,
                "initial": {"altitude_m": 4572.0, "airspeed_mps": 152.4, "xcg": 0.38},
                "inputs": [{"channel": "nz_cmd_g", "kind": "step", "start_s": 0.5, "amplitude": 2.0}],
                "test": {"gain_scale": 0.01}})
    a, b, differ = _same(sc)
    assert "angle of attack outside" in a.aborted and a.aborted == b.aborted
    assert differ == [] and len(a["t_s"]) == len(b["t_s"]) < 2000


def test_sensor_faults_of_every_kind_and_the_estimator_fly_the_same_bits():
    """Bias, runaway, noise (its own generator) and dropout faults on four channels, and a stuck
    vane that the estimator's monitor declares, the law then flying the estimated AoA."""
    sc = _scenario("faults", 8.0, [{"channel": "nz_cmd_g", "kind": "pulse", "start_s": 0.5, "duration_s": 4.0,
                                    "amplitude": 1.0}],
                   faults=[{"channel": "q_rps", "kind": "bias", "start_s": 1.0, "duration_s": 1.0,
                            "value": 0.01},
                           {"channel": "theta_rad", "kind": "runaway", "start_s": 2.0, "duration_s": 1.0,
                            "value": 0.005},
                           {"channel": "fz_mps2", "kind": "noise", "start_s": 1.5,
                            "duration_s": 2.0, "value": 0.2},
                           {"channel": "beta_rad", "kind": "dropout", "start_s": 3.0, "duration_s": 0.05},
                           {"channel": "alpha_rad", "kind": "stuck", "start_s": 2.5}],
                   estimator=True, sensors={"seed": 3})
    assert compiled_loop.eligible(sc)
    a, b, differ = _same(sc)
    assert differ == []
    assert np.nanmax(a["vane_failed"]) == 1.0 and np.any(a["input_faults"] > 0)


def test_flights_with_transport_faults_fly_the_python_path():
    assert compiled_loop.eligible(load_scenario("sil_default"))
    lossy = _scenario("loss", 1.0, [], transport={"loss": {"topics": ["/sensors/imu"], "probability": 0.5,
                                                           "start_s": 0.2, "end_s": 0.5}})
    assert not compiled_loop.eligible(lossy)


def test_the_reschedule_flies_the_compiled_discretisation_and_the_fallback_gives_the_same_bits(monkeypatch):
    """With NumPy's LAPACK found the reschedule never enters object mode; forced onto the
    object-mode ``_discretise`` (``AVAILABLE`` False) it does so at every reschedule (0.2 s) and
    the flight has the same bits."""
    sc = load_scenario("nz_step_15kft_500fps")
    calls = []
    real = compiled_loop._discretise
    monkeypatch.setattr(compiled_loop, "_discretise", lambda buf: calls.append(1) or real(buf))
    a = run(sc)
    assert calls == []
    monkeypatch.setattr(compiled_loop.cdisc, "AVAILABLE", False)
    b = run(sc)
    assert [k for k in a.signals if not np.array_equal(a[k], b[k], equal_nan=True)] == []
    assert len(calls) >= round(sc.duration_s / 0.2) - 2


def test_flights_with_and_without_the_estimator_share_one_compiled_loop():
    """A flight without the AoA estimator passes ``compiled_loop.no_estimator()`` in its place,
    of the same numba type, so ``loop`` has one specialisation (two before: the second compiled
    cold, about 50 s, on the first flight without the estimator, measured 2026-12-23)."""
    step = [{"channel": "nz_cmd_g", "kind": "step", "start_s": 0.2, "amplitude": 0.2}]
    for estimator in (False, True):
        r = run(_scenario(f"est_{estimator}", 0.5, step, estimator=estimator), compiled=True)
        assert len(r["t_s"]) == 50 and not r.aborted
    assert len(compiled_loop.loop.signatures) == 1, compiled_loop.loop.signatures
