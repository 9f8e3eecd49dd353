"""The estimator as a whole on steady plant samples: input validation and the model-bias learning."""

import math

import numpy as np
from f16_estimator.estimator import AoaEstimator, EstimatorSettings
from f16_plant.plant import evaluate
from f16_plant.sensors import IS, SensorSuite

from f16_plant import nominal, trim

P = nominal()


def steady_samples(seconds: float):
    tr = trim(P, altitude_m=4572.0, airspeed_mps=152.4)
    _, _, y = evaluate(tr.x, tr.u, P.packed, math.nan)
    s = SensorSuite(0.005, noise=False)
    for k in range(int(seconds / 0.005)):
        s.update(k * 0.005, y)
        if k % 2 == 1:
            yield s.sample(), tr.alpha_rad


def test_bias_is_learned_while_healthy_and_frozen_after_a_fault():
    """cz_scale 1.05 makes the model AoA about 5 % low; with the vane healthy the learned bias
    approaches (model - vane) with the 20 s time constant (within 10 % after 60 s); after a vane
    dropout it stays exactly where it was and the estimate keeps within 0.05 deg of the truth."""
    est = AoaEstimator(EstimatorSettings(cz_scale=1.05), 0.01, P)
    outs = [est.step(s) for s, _ in steady_samples(60.0)]
    gap = outs[-1].alpha_model_rad - outs[-1].alpha_used_rad       # model minus vane
    assert gap < 0 and abs(est.bias - gap) < 0.1 * abs(gap)
    frozen = est.bias
    for s, alpha in steady_samples(5.0):
        s = s.copy()
        s[IS["alpha_rad"]] = math.nan
        o = est.step(s)
        err = o.alpha_hat_rad - alpha
    assert o.vane_failed and o.cause == "dropout" and est.bias == frozen
    assert abs(err) < math.radians(0.05)


def test_a_nan_in_an_input_channel_holds_its_last_good_value():
    """A NaN pitch rate, airspeed or accelerometer sample: the frame's outputs stay finite and
    equal those of a frame given the last good values."""
    samples = [s for s, _ in steady_samples(2.0)]
    for ch in ("q_rps", "vt_mps", "fz_mps2"):
        a, b = AoaEstimator(dt_s=0.01, params=P), AoaEstimator(dt_s=0.01, params=P)
        for s in samples[:-1]:
            a.step(s)
            b.step(s)
        bad = samples[-1].copy()
        bad[IS[ch]] = math.nan
        good = samples[-1].copy()
        good[IS[ch]] = samples[-2][IS[ch]]
        oa, ob = a.step(bad), b.step(good)
        assert np.isfinite(oa.alpha_hat_rad) and oa.alpha_hat_rad == ob.alpha_hat_rad, ch
