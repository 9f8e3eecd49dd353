"""NASA TP-1538 F-16 aero tables: load, verify and stack (data in ``data/f16_hifi_aero``).

The files are byte copies of ``shared/data/f16_hifi_aero`` (Russell 2003 distribution, see the
README beside them, which gives provenance, axes and reshape order); ``SHA256SUMS`` pins them.
Tables with the same axes are stacked into one array so a single bracket search serves all of
them; the ``I_*`` constants name the layers. All angles on the axes are in degrees.
"""

from __future__ import annotations

import hashlib
from importlib import resources

import numpy as np

_DIR = "data/f16_hifi_aero"


def _path(name: str):
    return resources.files("f16_plant").joinpath(f"{_DIR}/{name}")


def verify_checksums() -> dict[str, tuple[str, str]]:
    """SHA-256 of every data file against ``SHA256SUMS``; returns the mismatches {file: (want, got)}."""
    bad = {}
    for line in _path("SHA256SUMS").read_text().splitlines():
        want, name = line.split()
        got = hashlib.sha256(_path(name).read_bytes()).hexdigest()
        if got != want:
            bad[name] = (want, got)
    return bad


def load(name: str, shape: tuple[int, ...]) -> np.ndarray:
    """One table file as a C-order array of ``shape`` (first axis in the name varies fastest)."""
    values = np.array(_path(name).read_text().split(), dtype=float)
    if values.size != int(np.prod(shape)):
        raise ValueError(f"{name}: expected {int(np.prod(shape))} values for shape {shape}, "
                         f"found {values.size}")
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{name}: non-finite values")
    return values.reshape(shape)


ALPHA1_DEG = load("ALPHA1.dat", (20,))
ALPHA2_DEG = load("ALPHA2.dat", (14,))
BETA1_DEG = load("BETA1.dat", (19,))
DH1_DEG = load("DH1.dat", (5,))
DH2_DEG = load("DH2.dat", (3,))
for _axis in (ALPHA1_DEG, ALPHA2_DEG, BETA1_DEG, DH1_DEG, DH2_DEG):
    assert np.all(np.diff(_axis) > 0), "breakpoints must increase strictly"

_N_A1, _N_A2, _N_B = ALPHA1_DEG.size, ALPHA2_DEG.size, BETA1_DEG.size

# (alpha1, beta, de) tables on DH1: [layer, k_de, j_beta, i_alpha]
I_CX, I_CZ, I_CM = range(3)
T_DH1 = np.stack([load(f, (5, _N_B, _N_A1)) for f in (
    "CX0120_ALPHA1_BETA1_DH1_201.dat", "CZ0120_ALPHA1_BETA1_DH1_301.dat",
    "CM0120_ALPHA1_BETA1_DH1_101.dat")])
# (alpha1, beta, de) tables on DH2
I_CN, I_CL = range(2)
T_DH2 = np.stack([load(f, (3, _N_B, _N_A1)) for f in (
    "CN0120_ALPHA1_BETA1_DH2_501.dat", "CL0120_ALPHA1_BETA1_DH2_601.dat")])
# (alpha1, beta) tables: [layer, j_beta, i_alpha]
I_CY, I_CY_R30, I_CN_R30, I_CL_R30, I_CY_A20, I_CN_A20, I_CL_A20 = range(7)
T_AB1 = np.stack([load(f, (_N_B, _N_A1)) for f in (
    "CY0320_ALPHA1_BETA1_401.dat", "CY0720_ALPHA1_BETA1_405.dat", "CN0720_ALPHA1_BETA1_503.dat",
    "CL0720_ALPHA1_BETA1_603.dat", "CY0620_ALPHA1_BETA1_403.dat", "CN0620_ALPHA1_BETA1_504.dat",
    "CL0620_ALPHA1_BETA1_604.dat")])
# (alpha2, beta) tables, LEF fully down (absolute values)
(I_CX_LEF, I_CZ_LEF, I_CM_LEF, I_CY_LEF, I_CN_LEF, I_CL_LEF,
 I_CY_A20_LEF, I_CN_A20_LEF, I_CL_A20_LEF) = range(9)
T_AB2 = np.stack([load(f, (_N_B, _N_A2)) for f in (
    "CX0820_ALPHA2_BETA1_202.dat", "CZ0820_ALPHA2_BETA1_302.dat", "CM0820_ALPHA2_BETA1_102.dat",
    "CY0820_ALPHA2_BETA1_402.dat", "CN0820_ALPHA2_BETA1_502.dat", "CL0820_ALPHA2_BETA1_602.dat",
    "CY0920_ALPHA2_BETA1_404.dat", "CN0920_ALPHA2_BETA1_505.dat", "CL0920_ALPHA2_BETA1_605.dat")])
# alpha1 tables: damping derivatives and the Brett corrections
(I_CXQ, I_CZQ, I_CMQ, I_CYP, I_CYR, I_CNR, I_CNP, I_CLP, I_CLR,
 I_DCNBETA, I_DCLBETA, I_DCM) = range(12)
T_A1 = np.stack([load(f, (_N_A1,)) for f in (
    "CX1120_ALPHA1_204.dat", "CZ1120_ALPHA1_304.dat", "CM1120_ALPHA1_104.dat",
    "CY1220_ALPHA1_408.dat", "CY1320_ALPHA1_406.dat", "CN1320_ALPHA1_506.dat",
    "CN1220_ALPHA1_508.dat", "CL1220_ALPHA1_608.dat", "CL1320_ALPHA1_606.dat",
    "CN9999_ALPHA1_brett.dat", "CL9999_ALPHA1_brett.dat", "CM9999_ALPHA1_brett.dat")])
# alpha2 tables: LEF increments of the damping derivatives (already increments)
(I_DCXQ_LEF, I_DCZQ_LEF, I_DCMQ_LEF, I_DCYP_LEF, I_DCYR_LEF, I_DCNP_LEF, I_DCNR_LEF,
 I_DCLP_LEF, I_DCLR_LEF) = range(9)
T_A2 = np.stack([load(f, (_N_A2,)) for f in (
    "CX1420_ALPHA2_205.dat", "CZ1420_ALPHA2_305.dat", "CM1420_ALPHA2_105.dat",
    "CY1520_ALPHA2_409.dat", "CY1620_ALPHA2_407.dat", "CN1520_ALPHA2_509.dat",
    "CN1620_ALPHA2_507.dat", "CL1520_ALPHA2_609.dat", "CL1620_ALPHA2_607.dat")])
ETA_EL = load("ETA_DH1_brett.dat", (5,))  # multiplier on basic Cm vs elevator, on DH1

for _t in (T_DH1, T_DH2, T_AB1, T_AB2, T_A1, T_A2, ETA_EL):
    _t.flags.writeable = False
