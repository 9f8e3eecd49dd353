"""Aircraft and environment parameters (SI), loaded once from ``data/aircraft_f16.yaml``.

``AircraftParams`` is the one parameter object of the plant: mass properties, CG, geometry,
engine angular momentum, accelerometer position, actuator and LEF data, and the environment
models (atmosphere, gravity), and the aerodynamic dispersion of an uncertainty study
(``f16_plant.uncertainty``; nominal: all scales 1). It is frozen; derive variants with
:meth:`AircraftParams.replace`, :meth:`AircraftParams.with_weight_factor` or
:meth:`AircraftParams.with_xcg` so weight and CG sweeps are one line. ``packed`` is the flat
float64 vector the compiled kernels read; the ``P_*`` indices below are its only layout definition.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import cache
from importlib import resources

import numpy as np
import yaml

from f16_plant.units import DEG, FT, G0_MPS2, LB, SLUG, SLUG_FT2

ATMOSPHERE_MODELS = ("isa1976", "stevens_lewis")
GRAVITY_MODELS = ("inverse_square", "constant")

# Layout of AircraftParams.packed (float64).
(P_MASS_KG, P_IXX, P_IYY, P_IZZ, P_IXZ, P_S_M2, P_SPAN_M, P_CBAR_M, P_XCG, P_XCG_REF,
 P_HENG, P_ACC_X, P_ACC_Y, P_ACC_Z, P_DA_NORM_DEG, P_DR_NORM_DEG,
 P_DE_MIN, P_DE_MAX, P_DE_RATE, P_DE_K,
 P_DA_MIN, P_DA_MAX, P_DA_RATE, P_DA_K,
 P_DR_MIN, P_DR_MAX, P_DR_RATE, P_DR_K,
 P_LEF_MIN, P_LEF_MAX, P_LEF_RATE, P_LEF_K,
 P_LEF_ALPHA_GAIN, P_LEF_QBAR_PS_GAIN_RAD, P_LEF_BIAS_RAD, P_LEF_BREAK,
 P_ATMOS, P_GRAVITY, P_G_CONST) = range(39)
# then the aero dispersion (f16_plant.uncertainty): 13 scales of the build-up's terms (cx, cz,
# cm_de, cm_q, cy_beta, cl_beta, cn_beta, cl_da, cl_dr, cn_da, cn_dr, cl_p, cn_r), the moment
# reference shift (c-bar)
(P_K_CX, P_K_CZ, P_K_CMDE, P_K_CMQ, P_K_CYB, P_K_CLB, P_K_CNB, P_K_CLDA, P_K_CLDR, P_K_CNDA, P_K_CNDR,
 P_K_CLP, P_K_CNR, P_CM_REF_SHIFT) = range(39, 53)
N_PACKED = 53
NOMINAL_AERO_DISPERSION = (1.0,) * 13 + (0.0,)


@dataclass(frozen=True)
class Actuator:
    """First-order actuator with position and rate limits (rad, rad/s, 1/s)."""

    min_rad: float
    max_rad: float
    rate_rad_s: float
    bandwidth_rad_s: float

    def __post_init__(self) -> None:
        if not self.min_rad < self.max_rad:
            raise ValueError(f"actuator min_rad={self.min_rad} must be < max_rad={self.max_rad}")
        if self.rate_rad_s <= 0 or self.bandwidth_rad_s <= 0:
            raise ValueError("actuator rate_rad_s and bandwidth_rad_s must be > 0")


@dataclass(frozen=True)
class LefLaw:
    """LEF command law dLEF = k_a * alpha_f + k_q * qbar/ps + bias, alpha_f = (2s+w)/(s+w) alpha."""

    alpha_gain: float  # rad/rad
    qbar_over_ps_gain_rad: float  # rad per unit qbar/ps
    bias_rad: float
    lead_lag_break_rad_s: float


@dataclass(frozen=True)
class AircraftParams:
    """F-16 parameters in SI units (kg, m, kg m^2, rad, s).

    Inertias are about the CG in body axes (FRD); ``ixz_kgm2`` is the product of inertia with
    the Stevens & Lewis sign convention (I = [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]]).
    ``xcg`` and ``xcg_ref`` are fractions of the mean aerodynamic chord; ``accel_pos_b_m`` is the
    accelerometer position relative to the CG in body axes (m). ``atmosphere`` is ``"isa1976"``
    (project decision) or ``"stevens_lewis"`` (the Russell / S&L air-data fit, for validation);
    ``gravity`` is ``"inverse_square"`` (g0 (R/(R+h))^2) or ``"constant"`` (``gravity_mps2``).
    """

    mass_kg: float
    ixx_kgm2: float
    iyy_kgm2: float
    izz_kgm2: float
    ixz_kgm2: float
    wing_area_m2: float
    span_m: float
    mac_m: float
    xcg: float
    xcg_ref: float
    engine_momentum_kgm2_s: float
    accel_pos_b_m: tuple[float, float, float]
    aileron_norm_deg: float
    rudder_norm_deg: float
    elevator: Actuator
    aileron: Actuator
    rudder: Actuator
    lef: Actuator
    lef_law: LefLaw
    atmosphere: str = "isa1976"
    gravity: str = "inverse_square"
    gravity_mps2: float = G0_MPS2
    aero_dispersion: tuple[float, ...] = NOMINAL_AERO_DISPERSION   # f16_plant.uncertainty.aero_vector
    packed: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("mass_kg", "ixx_kgm2", "iyy_kgm2", "izz_kgm2", "wing_area_m2", "span_m",
                     "mac_m", "aileron_norm_deg", "rudder_norm_deg", "gravity_mps2"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name}={value!r} must be finite and > 0")
        if not 0.0 <= self.xcg <= 1.0:
            raise ValueError(f"xcg={self.xcg!r} (fraction of c-bar) outside [0, 1]")
        if self.ixx_kgm2 * self.izz_kgm2 <= self.ixz_kgm2**2:
            raise ValueError("inertia tensor not positive definite (Ixx*Izz <= Ixz^2)")
        if self.atmosphere not in ATMOSPHERE_MODELS:
            raise ValueError(f"atmosphere={self.atmosphere!r}; valid options: {ATMOSPHERE_MODELS}")
        if len(self.aero_dispersion) != len(NOMINAL_AERO_DISPERSION) or not all(
                math.isfinite(v) for v in self.aero_dispersion):
            raise ValueError(f"aero_dispersion must be {len(NOMINAL_AERO_DISPERSION)} finite numbers")
        if self.gravity not in GRAVITY_MODELS:
            raise ValueError(f"gravity={self.gravity!r}; valid options: {GRAVITY_MODELS}")
        object.__setattr__(self, "packed", self._pack())

    def _pack(self) -> np.ndarray:
        p = np.zeros(N_PACKED)
        p[[P_MASS_KG, P_IXX, P_IYY, P_IZZ, P_IXZ]] = (
            self.mass_kg, self.ixx_kgm2, self.iyy_kgm2, self.izz_kgm2, self.ixz_kgm2)
        p[[P_S_M2, P_SPAN_M, P_CBAR_M, P_XCG, P_XCG_REF, P_HENG]] = (
            self.wing_area_m2, self.span_m, self.mac_m, self.xcg, self.xcg_ref,
            self.engine_momentum_kgm2_s)
        p[[P_ACC_X, P_ACC_Y, P_ACC_Z]] = self.accel_pos_b_m
        p[[P_DA_NORM_DEG, P_DR_NORM_DEG]] = (self.aileron_norm_deg, self.rudder_norm_deg)
        for base, act in ((P_DE_MIN, self.elevator), (P_DA_MIN, self.aileron),
                          (P_DR_MIN, self.rudder), (P_LEF_MIN, self.lef)):
            p[base:base + 4] = (act.min_rad, act.max_rad, act.rate_rad_s, act.bandwidth_rad_s)
        law = self.lef_law
        p[[P_LEF_ALPHA_GAIN, P_LEF_QBAR_PS_GAIN_RAD, P_LEF_BIAS_RAD, P_LEF_BREAK]] = (
            law.alpha_gain, law.qbar_over_ps_gain_rad, law.bias_rad, law.lead_lag_break_rad_s)
        p[P_ATMOS] = ATMOSPHERE_MODELS.index(self.atmosphere)
        p[P_GRAVITY] = GRAVITY_MODELS.index(self.gravity)
        p[P_G_CONST] = self.gravity_mps2
        p[P_K_CX:P_CM_REF_SHIFT + 1] = self.aero_dispersion
        p.flags.writeable = False
        return p

    def replace(self, **changes) -> AircraftParams:
        """Copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def with_xcg(self, xcg: float) -> AircraftParams:
        """Copy with the CG at ``xcg`` (fraction of c-bar)."""
        return self.replace(xcg=xcg)

    def with_weight_factor(self, factor: float) -> AircraftParams:
        """Copy with mass and inertias scaled by ``factor`` (inertia scales with mass, see
        f16-validation-numbers.md, Decisions: no better data for off-nominal loadings)."""
        if not (math.isfinite(factor) and factor > 0):
            raise ValueError(f"weight factor={factor!r} must be finite and > 0")
        return self.replace(mass_kg=self.mass_kg * factor, ixx_kgm2=self.ixx_kgm2 * factor,
                            iyy_kgm2=self.iyy_kgm2 * factor, izz_kgm2=self.izz_kgm2 * factor,
                            ixz_kgm2=self.ixz_kgm2 * factor)

    @property
    def weight_n(self) -> float:
        """Weight at standard gravity (N)."""
        return self.mass_kg * G0_MPS2


def _actuator(d: dict) -> Actuator:
    return Actuator(d["min_deg"] * DEG, d["max_deg"] * DEG, d["rate_deg_s"] * DEG,
                    d["bandwidth_rad_s"])


@cache
def _load_data() -> dict:
    text = resources.files("f16_plant").joinpath("data/aircraft_f16.yaml").read_text()
    return yaml.safe_load(text)


def nominal() -> AircraftParams:
    """Nominal F-16 of this project: 20 500 lb, CG 0.30 c-bar, Heng 160 slug ft^2/s, ISA."""
    d = _load_data()
    m, g, lef = d["mass"], d["geometry"], d["leading_edge_flap"]
    return AircraftParams(
        mass_kg=m["weight_lb"] * LB,
        ixx_kgm2=m["ixx_slug_ft2"] * SLUG_FT2, iyy_kgm2=m["iyy_slug_ft2"] * SLUG_FT2,
        izz_kgm2=m["izz_slug_ft2"] * SLUG_FT2, ixz_kgm2=m["ixz_slug_ft2"] * SLUG_FT2,
        wing_area_m2=g["wing_area_ft2"] * FT**2, span_m=g["span_ft"] * FT, mac_m=g["mac_ft"] * FT,
        xcg=g["xcg_nominal_mac"], xcg_ref=g["xcg_ref_mac"],
        engine_momentum_kgm2_s=d["engine"]["angular_momentum_slug_ft2_s"] * SLUG_FT2,
        accel_pos_b_m=(g["accelerometer_ahead_of_cg_ft"] * FT, 0.0, 0.0),
        aileron_norm_deg=d["aero"]["aileron_normalisation_deg"],
        rudder_norm_deg=d["aero"]["rudder_normalisation_deg"],
        elevator=_actuator(d["actuators"]["elevator"]),
        aileron=_actuator(d["actuators"]["aileron"]),
        rudder=_actuator(d["actuators"]["rudder"]),
        lef=Actuator(lef["min_deg"] * DEG, lef["max_deg"] * DEG, lef["rate_deg_s"] * DEG,
                     1.0 / lef["tau_s"]),
        lef_law=LefLaw(lef["alpha_gain"], lef["qbar_over_ps_gain_deg"] * DEG,
                       lef["bias_deg"] * DEG, lef["lead_lag_break_rad_s"]),
    )


RUSSELL_MASS_SLUG = 636.94  # Russell 2003 nlplant.c
RUSSELL_G_FPS2 = 32.17  # Russell 2003 nlplant.c


def russell_2003() -> AircraftParams:
    """The settings of Russell's distributed hi-fi model, for validation only.

    Mass 636.94 slug, Heng = 0, aileron / 21.5 deg, Stevens & Lewis air data, constant
    g = 32.17 ft/s^2, xcg 0.30. The Czq slip of nlplant.c is *not* reproduced (a known defect).
    """
    return nominal().replace(mass_kg=RUSSELL_MASS_SLUG * SLUG, engine_momentum_kgm2_s=0.0,
                             aileron_norm_deg=21.5, atmosphere="stevens_lewis",
                             gravity="constant", gravity_mps2=RUSSELL_G_FPS2 * FT)
