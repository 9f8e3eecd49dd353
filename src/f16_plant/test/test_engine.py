"""Stevens & Lewis engine: table values at grid points, gearing, power lag, envelope."""

import pytest
from f16_plant.engine import THRUST_IDLE_LBF, THRUST_MAX_LBF, THRUST_MIL_LBF, power_rate, rtau, tgear, thrust
from f16_plant.units import FT, LBF

from f16_plant import status

MACHS = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
ALTS_FT = [0, 10000, 20000, 30000, 40000, 50000]


@pytest.mark.parametrize("power,table", [(0.0, THRUST_IDLE_LBF), (50.0, THRUST_MIL_LBF),
                                         (100.0, THRUST_MAX_LBF)])
def test_table_values_at_grid_points(power, table):
    for m, mach in enumerate(MACHS):
        for i, h_ft in enumerate(ALTS_FT):
            t_n, _ = thrust(power, h_ft * FT, mach)
            assert t_n / LBF == pytest.approx(table[m, i], rel=1e-12, abs=1e-9)


def test_idle_mach_06_10000ft_is_minus_710():
    assert THRUST_IDLE_LBF[3, 1] == -710.0
    assert thrust(0.0, 10000 * FT, 0.6)[0] / LBF == pytest.approx(-710.0, abs=1e-9)


def test_power_interpolation():
    idle, mil, mx = THRUST_IDLE_LBF[2, 1], THRUST_MIL_LBF[2, 1], THRUST_MAX_LBF[2, 1]
    assert thrust(25.0, 10000 * FT, 0.4)[0] / LBF == pytest.approx(idle + 0.5 * (mil - idle))
    assert thrust(75.0, 10000 * FT, 0.4)[0] / LBF == pytest.approx(mil + 0.5 * (mx - mil))


def test_throttle_gearing():
    assert tgear(0.0) == 0.0
    assert tgear(0.77) == pytest.approx(50.0038)
    # the published constants leave a 0.0012-point step at the kink (217.38*0.77 - 117.38 = 50.0026)
    assert tgear(0.7700001) == pytest.approx(50.0026, abs=1e-4)
    assert tgear(1.0) == pytest.approx(100.0)


def test_power_lag_rate_switch_at_50_percent():
    assert rtau(10.0) == 1.0 and rtau(60.0) == 0.1 and rtau(35.0) == pytest.approx(0.64)
    assert power_rate(30.0, 40.0) == pytest.approx(10.0)  # both below 50: target Pc, rtau(10)=1
    assert power_rate(10.0, 45.0) == pytest.approx(0.64 * 35.0)  # rtau(35)
    assert power_rate(40.0, 80.0) == pytest.approx(1.0 * 20.0)  # crossing up: target 60, rtau(20)
    assert power_rate(55.0, 80.0) == pytest.approx(5.0 * 25.0)  # both above: rate 5
    assert power_rate(60.0, 30.0) == pytest.approx(5.0 * -20.0)  # crossing down: target 40, rate 5


def test_envelope_flag_and_edge_hold():
    t_in, f_in = thrust(60.0, 15000 * FT, 0.9)
    assert f_in == 0 and t_in > 0
    t_sup, f_sup = thrust(60.0, 3000.0, 1.2)
    assert f_sup & status.ENGINE_ENVELOPE
    assert t_sup == pytest.approx(thrust(60.0, 3000.0, 1.0)[0])
    t_hi, f_hi = thrust(60.0, 16000.0, 0.5)
    assert f_hi & status.ENGINE_ENVELOPE
    assert t_hi == pytest.approx(thrust(60.0, 50000 * FT, 0.5)[0])
