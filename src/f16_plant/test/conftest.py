"""Shared fixtures: the nominal parameters and the Russell 2003 validation trims."""

import pytest
from f16_plant.units import FT

from f16_plant import nominal, russell_2003, trim

RUSSELL_H_M = 15000 * FT
RUSSELL_V_MPS = 500 * FT


@pytest.fixture(scope="session")
def params():
    return nominal()


@pytest.fixture(scope="session")
def trim_nominal(params):
    """Project decisions, engine flying: 15 000 ft, 500 ft/s, xcg 0.30."""
    return trim(params, altitude_m=RUSSELL_H_M, airspeed_mps=RUSSELL_V_MPS)


@pytest.fixture(scope="session")
def trim_nominal_bypass(params):
    """Project decisions, thrust as an input (engine bypassed, as in Russell 2003)."""
    return trim(params, altitude_m=RUSSELL_H_M, airspeed_mps=RUSSELL_V_MPS, engine=False)


@pytest.fixture(scope="session")
def trim_russell():
    """Russell's settings (S&L air data, g = 32.17, Heng = 0, aileron/21.5), engine bypassed."""
    return trim(russell_2003(), altitude_m=RUSSELL_H_M, airspeed_mps=RUSSELL_V_MPS, engine=False)
