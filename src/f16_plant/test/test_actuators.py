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
