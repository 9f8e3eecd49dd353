"""Shared fixtures: the default design config and the published 15 000 ft / 500 ft/s point."""

import pytest
from f16_design.config import load_design_config
from f16_design.design import design_point, plant_at
from f16_design.grid import GridPoint
from f16_plant.atmosphere import isa1976
from f16_plant.units import FT

from f16_plant import nominal

REF_H_M = 15000 * FT
REF_V_MPS = 500 * FT


@pytest.fixture(scope="session")
def cfg():
    return load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)


@pytest.fixture(scope="session")
def ref_point():
    """15 000 ft, 500 ft/s (Mach 0.473 in ISA), xcg 0.30, nominal weight."""
    return GridPoint(REF_H_M, REF_V_MPS / float(isa1976(REF_H_M)[3]), 0.30, 1.0)


@pytest.fixture(scope="session")
def ref_plant(ref_point):
    """The design plant (V, alpha, q, theta; LEF residualised)."""
    return plant_at(ref_point)[1]


@pytest.fixture(scope="session")
def ref_plant_analysis(ref_point):
    """The analysis plant (with the LEF states)."""
    return plant_at(ref_point)[2]


@pytest.fixture(scope="session")
def ref_design(ref_point, cfg):
    return design_point(ref_point, cfg)
