"""Unit factors: multiply to go into SI, divide to come out (AeroSandbox convention).

Every conversion factor of the project lives here and only here. Exact definitions
(NIST SP 811) unless noted.
"""

import math

FT = 0.3048  # m per ft (exact)
LB = 0.45359237  # kg per pound-mass (exact)
G0_MPS2 = 9.80665  # standard gravity, m/s^2 (exact, CGPM 1901)
LBF = LB * G0_MPS2  # N per pound-force (exact)
SLUG = LBF / FT  # kg per slug = 14.5939... kg
SLUG_FT2 = SLUG * FT**2  # kg m^2 per slug ft^2
SLUG_FT3 = SLUG / FT**3  # kg/m^3 per slug/ft^3
PSF = LBF / FT**2  # Pa per lbf/ft^2
RANKINE = 5.0 / 9.0  # K per degree Rankine
DEG = math.pi / 180.0  # rad per deg
KNOT = 1852.0 / 3600.0  # m/s per knot (exact)

__all__ = ["DEG", "FT", "G0_MPS2", "KNOT", "LB", "LBF", "PSF", "RANKINE", "SLUG", "SLUG_FT2", "SLUG_FT3"]
