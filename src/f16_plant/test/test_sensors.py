"""Sensor models: latency, noise density, bias, quantisation, reproducibility, faults."""

import math

import numpy as np
import pytest
from f16_plant.plant import IY, N_OUTPUT
from f16_plant.sensors import DEFAULT_CHANNELS, IS, Fault, SensorSuite, channels_with

DT = 0.005


def truth(alpha=0.1, q=0.0, fz=-9.80665):
    y = np.zeros(N_OUTPUT)
    y[IY["alpha_rad"]], y[IY["q_rps"]], y[IY["fz_acc_mps2"]] = alpha, q, fz
    y[IY["vt_mps"]], y[IY["ps_pa"]], y[IY["mach"]] = 150.0, 57000.0, 0.47
    return y


def test_latency_is_20_ms_and_nz_comes_from_the_accelerometer():
    s = SensorSuite(DT, noise=False)
    out = []
    for k in range(40):
        s.update(k * DT, truth(alpha=0.1 if k < 10 else 0.2))
        out.append(s.sample()[IS["alpha_rad"]])
    # the step enters at update 10 (t = 50 ms): delivered 20 ms (4 steps) later, on a 100 Hz sample
    first = next(i for i, v in enumerate(out) if abs(v - 0.2) < 1e-3)
    assert first - 10 == pytest.approx(4, abs=1)
    assert s.sample()[IS["nz_g"]] == pytest.approx(1.0, abs=1e-3)      # bias 1 mg on fz


def test_noise_standard_deviation_follows_the_density():
    """sigma = N sqrt(f_s / 2): gyro 8.7e-5 rad/s/sqrt(Hz) at 200 Hz -> 8.7e-4 rad/s."""
    s = SensorSuite(DT, seed=3)
    vals = []
    for k in range(20000):
        s.update(k * DT, truth())
        vals.append(s.sample()[IS["q_rps"]])
    spec = next(c for c in DEFAULT_CHANNELS if c.name == "q_rps")
    sigma = spec.noise_density * math.sqrt(spec.rate_hz / 2)
    v = np.array(vals[10:])
    assert np.std(v) == pytest.approx(sigma, rel=0.05)
    assert np.mean(v) == pytest.approx(spec.bias, abs=3 * sigma / math.sqrt(len(v) / 2))


def test_bias_quantisation_and_seed():
    ch = channels_with(alpha_rad={"bias": 0.01, "noise_density": 0.0, "quantum": 0.001})
    s = SensorSuite(DT, ch)
    for k in range(10):
        s.update(k * DT, truth(alpha=0.12345))
    assert s.sample()[IS["alpha_rad"]] == pytest.approx(0.133, abs=1e-12)

    def run(seed):
        s = SensorSuite(DT, seed=seed)
        for k in range(50):
            s.update(k * DT, truth())
        return s.sample()
    assert np.array_equal(run(7), run(7)) and not np.array_equal(run(7), run(8))


@pytest.mark.parametrize(("kind", "value", "check"), [
    ("stuck", 0.0, lambda v: abs(v - 0.1) < 2e-3),         # holds the pre-fault reading
    ("bias", 0.05, lambda v: abs(v - 0.25) < 2e-3),
    ("runaway", 0.1, lambda v: abs(v - (0.2 + 0.1 * 0.17)) < 1.5e-3),   # read at 0.27 s
    ("dropout", 0.0, lambda v: math.isnan(v)),
])
def test_faults(kind, value, check):
    s = SensorSuite(DT, faults=(Fault("alpha_rad", kind, 0.1, value=value),), noise=False)
    for k in range(60):             # truth alpha steps 0.1 -> 0.2 at the fault time
        s.update(k * DT, truth(alpha=0.1 if k * DT < 0.1 else 0.2))
    assert check(s.sample()[IS["alpha_rad"]]), s.sample()[IS["alpha_rad"]]


def test_bad_specs_are_named():
    with pytest.raises(ValueError, match="rate_hz"):
        channels_with(q_rps={"rate_hz": 0.0})
    with pytest.raises(ValueError, match="fault kind"):
        Fault("alpha_rad", "melted", 1.0)
    with pytest.raises(ValueError, match="unknown sensor channels"):
        channels_with(aoa={"bias": 1.0})


def test_every_channel_delivers_what_was_measured_exactly_20_ms_earlier():
    """The 80 ms loop budget assumes 20 ms of sensor latency on every channel (module docstring).
    Truth = a ramp equal to time on every output; biases and quantisation off: each newly
    delivered value is the truth of 20 ms before (to the ramp's float rounding), so a 15 ms
    latency (issue 13: it passed the offline suite) or a 25 ms one fails."""
    from f16_plant.sensors import CHANNEL_NAMES

    chans = channels_with(**{c.name: {"bias": 0.0, "quantum": 0.0} for c in DEFAULT_CHANNELS})
    s = SensorSuite(DT, chans, noise=False)
    seen = {n: [] for n in CHANNEL_NAMES}
    for k in range(60):
        t = k * DT
        s.update(t, np.full(N_OUTPUT, t))
        new, _ = s.delivered()
        vals = s.channel_values()
        for i, n in enumerate(CHANNEL_NAMES):
            if new[i]:
                seen[n].append(t - vals[i])
    for n, lat in seen.items():
        assert len(lat) >= 5, n
        np.testing.assert_allclose(lat, 0.020, atol=1e-9, err_msg=n)
