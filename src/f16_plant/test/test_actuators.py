"""Actuators (first order, position and rate limits) and the LEF law."""

import math

import numpy as np
import pytest
from f16_plant.actuators import first_order
from f16_plant.state import U_DE, X_DE

from f16_plant import F16Plant


def test_first_order_linear_rate_and_position_limits():
    k, rate = 20.2, math.radians(60)
    assert first_order(0.0, 0.001, -0.4, 0.4, rate, k) == pytest.approx(k * 0.001)
    assert first_order(0.0, 0.3, -0.4, 0.4, rate, k) == pytest.approx(rate)  # rate-limited
    assert first_order(0.0, -0.3, -0.4, 0.4, rate, k) == pytest.approx(-rate)
    # command beyond the stop is clamped: aims at 0.4, not 1.0
    assert first_order(0.399, 1.0, -0.4, 0.4, rate, k) == pytest.approx(k * 0.001)


def test_elevator_small_step_time_constant(params, trim_nominal):
    """0.1 deg step: after tau = 1/20.2 s the elevator has moved 1 - e^-1 of the step
    (RK4 at 1 ms on a 49.5 ms time constant: error < 1e-6 relative)."""
    plant = F16Plant(params)
    step = math.radians(0.1)
    u = trim_nominal.u.copy()
    u[U_DE] += step
    x = trim_nominal.x.copy()
    n = 99  # 99 ms = 2 tau
    xs = plant.simulate(x, np.tile(u, (n, 1)), 1e-3).x
    moved = (xs[:, X_DE] - x[X_DE]) / step
    tau = 1 / 20.2
    t = np.arange(n + 1) * 1e-3
    np.testing.assert_allclose(moved, 1 - np.exp(-t / tau), atol=1e-6)


def test_elevator_large_step_rate_limited(params, trim_nominal):
    """10 deg step: 60 deg/s rate limit, so after 0.1 s the elevator moved 6 deg."""
    plant = F16Plant(params)
    u = trim_nominal.u.copy()
    u[U_DE] += math.radians(10)
    th = plant.simulate(trim_nominal.x, np.tile(u, (100, 1)), 1e-3)
    moved = math.degrees(th.x[100, X_DE] - trim_nominal.x[X_DE])
    assert moved == pytest.approx(6.0, abs=1e-6)


def test_elevator_command_beyond_stop_clamped(params, trim_nominal):
    plant = F16Plant(params)
    u = trim_nominal.u.copy()
    u[U_DE] = math.radians(-40)
    th = plant.simulate(trim_nominal.x, np.tile(u, (600, 1)), 1e-3)
    assert math.degrees(th.x[:, X_DE].min()) >= -25.0 - 1e-9
    assert math.degrees(th.x[-1, X_DE]) == pytest.approx(-25.0, abs=0.05)


def test_trim_lef_is_the_steady_law(trim_nominal):
    """dLEF = 1.38 alpha - 9.05 qbar/ps + 1.45 (deg), recomputed here from the trim outputs."""
    from f16_plant.atmosphere import isa1976
    ps = isa1976(trim_nominal.altitude_m)[1]
    want = 1.38 * math.degrees(trim_nominal.alpha_rad) - 9.05 * trim_nominal.qbar_pa / ps + 1.45
    assert math.degrees(trim_nominal.lef_rad) == pytest.approx(want, abs=1e-9)
    assert trim_nominal.x[18] == pytest.approx(-trim_nominal.alpha_rad)  # lead-lag at rest


@pytest.mark.parametrize("channel, state, limit_deg, rate_deg_s", [
    (2, 15, 21.5, 80.0),      # aileron (NASA TP-1538 table: +-21.5 deg, 80 deg/s)
    (3, 16, 30.0, 120.0),     # rudder (+-30 deg, 120 deg/s)
])
def test_aileron_and_rudder_rate_limit_and_stop(params, trim_nominal, channel, state, limit_deg,
                                                rate_deg_s):
    """A 40 deg command: the surface moves at its rate limit (0.1 s -> rate/10 deg) and ends
    on its stop, never beyond it, both ways."""
    plant = F16Plant(params)
    for sign in (1.0, -1.0):
        u = trim_nominal.u.copy()
        u[channel] = sign * math.radians(40.0)
        th = plant.simulate(trim_nominal.x, np.tile(u, (100, 1)), 1e-3)
        moved = math.degrees(th.x[100, state] - trim_nominal.x[state])
        assert moved == pytest.approx(sign * rate_deg_s / 10.0, abs=1e-6)
        x = trim_nominal.x.copy()
        x[state] = sign * math.radians(limit_deg - 1.0)
        th = plant.simulate(x, np.tile(u, (300, 1)), 1e-3)
        assert np.degrees(np.abs(th.x[:, state])).max() <= limit_deg + 1e-9
        assert math.degrees(th.x[-1, state]) == pytest.approx(sign * limit_deg, abs=0.01)


def test_lef_lead_lag_is_2s_plus_7_25_over_s_plus_7_25():
    """alpha_f = (2s + 7.25)/(s + 7.25) alpha: a 1 deg alpha step gives 1 + e^(-7.25 t) deg
    (integrated here at 0.1 ms with the plant's own filter derivative)."""
    from f16_plant.actuators import lef_filter
    from f16_plant.params import nominal

    prm = nominal().packed
    a, x, dt = math.radians(1.0), -0.0, 1e-4         # filter at rest for alpha = 0
    out = []
    for _ in range(5001):
        af, xdot = lef_filter(a, x, prm)
        out.append(af)
        k1 = xdot
        k2 = lef_filter(a, x + 0.5 * dt * k1, prm)[1]
        k3 = lef_filter(a, x + 0.5 * dt * k2, prm)[1]
        k4 = lef_filter(a, x + dt * k3, prm)[1]
        x += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6
    t = np.arange(5001) * dt
    np.testing.assert_allclose(np.degrees(out), 1.0 + np.exp(-7.25 * t), atol=1e-9)


def test_lef_command_travel_is_0_to_25_deg():
    from f16_plant.actuators import lef_command
    from f16_plant.params import nominal

    prm = nominal().packed
    assert math.degrees(lef_command(math.radians(30.0), 0.1, prm)) == pytest.approx(25.0)
    assert math.degrees(lef_command(math.radians(-8.0), 0.1, prm)) == pytest.approx(0.0)
    mid = 1.38 * 5.0 - 9.05 * 0.1 + 1.45
    assert math.degrees(lef_command(math.radians(5.0), 0.1, prm)) == pytest.approx(mid, abs=1e-12)


def test_lef_follows_its_command_with_tau_0_136_s_and_25_deg_s(params, trim_nominal):
    """The flap 1 deg below its command returns with tau 0.136 s (after one tau: 1 - e^-1 of
    the way, to 0.01 deg: the command itself moves a little as alpha responds); 10 deg below it
    moves at 25 deg/s (2.5 deg in 0.1 s)."""
    plant = F16Plant(params)
    u = np.tile(trim_nominal.u, (136, 1))
    x = trim_nominal.x.copy()
    x[17] -= math.radians(1.0)
    th = plant.simulate(x, u, 1e-3)
    gap0 = th.output("lef_cmd_rad")[0] - th.x[0, 17]
    gap = th.output("lef_cmd_rad")[-1] - th.x[-1, 17]
    assert math.degrees(gap) == pytest.approx(math.degrees(gap0) * math.exp(-1.0), abs=0.01)
    x = trim_nominal.x.copy()
    x[17] = trim_nominal.x[17] - math.radians(10.0)
    th = plant.simulate(x, np.tile(trim_nominal.u, (100, 1)), 1e-3)
    assert math.degrees(th.x[100, 17] - x[17]) == pytest.approx(2.5, abs=1e-6)
