"""ISA 1976 against the U.S. Standard Atmosphere 1976 tables (geometric altitude), and gravity."""

import pytest
from f16_plant.atmosphere import gravity, isa1976, stevens_lewis_air

# (h m, T K, p Pa, rho kg/m^3, a m/s): NOAA-S/T 76-1562 Table I, printed to 5-6 digits,
# hence rel 1e-4.
USSA_1976 = [(0.0, 288.150, 101325.0, 1.2250, 340.294),
             (5000.0, 255.676, 54048.0, 0.73643, 320.545),
             (11000.0, 216.774, 22700.0, 0.36480, 295.154),
             (20000.0, 216.650, 5529.3, 0.088910, 295.069)]


@pytest.mark.parametrize("h,t,p,rho,a", USSA_1976)
def test_isa_1976_table(h, t, p, rho, a):
    t_k, p_pa, rho_kgm3, a_mps, ok = isa1976(h)
    assert ok
    assert t_k == pytest.approx(t, rel=1e-5)
    assert p_pa == pytest.approx(p, rel=1e-4)
    assert rho_kgm3 == pytest.approx(rho, rel=1e-4)
    assert a_mps == pytest.approx(a, rel=1e-5)


def test_range_flag():
    assert not isa1976(32500.0)[4] and not isa1976(-600.0)[4] and isa1976(31999.0)[4]


def test_gravity_inverse_square():
    assert gravity(0.0, 0, 0.0) == pytest.approx(9.80665, rel=1e-12)
    assert gravity(10000.0, 0, 0.0) == pytest.approx(9.7759, rel=1e-4)  # USSA 1976 Table I
    assert gravity(5000.0, 1, 9.8) == 9.8


def test_stevens_lewis_fit_close_to_isa():
    """The Russell / S&L air-data fit is within 0.2 % of ISA density at 15 000 ft (measured
    +0.16 %): the size of the atmosphere decision's effect."""
    rho_sl = stevens_lewis_air(4572.0)[2]
    assert rho_sl / isa1976(4572.0)[2] == pytest.approx(1.0, abs=2e-3)
