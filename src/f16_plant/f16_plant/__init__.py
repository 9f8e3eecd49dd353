"""F-16 plant core (ROS-free): NASA TP-1538 hi-fi aero, S&L engine, ISA, 6-DOF, trim, linearise.

Quick start::

    from f16_plant import F16Plant, nominal, trim, linearize
    tr = trim(nominal(), altitude_m=4572.0, airspeed_mps=152.4)
    plant = F16Plant(nominal())
    x1, flags = plant.step(tr.x, tr.u, 0.01)
"""

# ruff: noqa: E402
from f16_plant import jit_cache

jit_cache.check()                    # before any compiled kernel is loaded from numba's cache

from f16_plant.linearize import Linearization, linearize
from f16_plant.params import AircraftParams, nominal, russell_2003
from f16_plant.plant import F16Plant, Outputs, TimeHistory
from f16_plant.status import EnvelopeError
from f16_plant.trim import TrimError, TrimResult, trim

__version__ = "0.1.0"
__all__ = ["AircraftParams", "EnvelopeError", "F16Plant", "Linearization", "Outputs",
           "TimeHistory", "TrimError", "TrimResult", "linearize", "nominal", "russell_2003",
           "trim"]
