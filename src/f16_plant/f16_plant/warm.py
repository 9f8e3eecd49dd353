"""Loading the compiled (numba) kernels before a flight instead of in its first frames.

A kernel compiled with ``cache=True`` is loaded from its on-disk cache the first time a process
calls it: measured here, the AoA estimator's first frame took 0.31 s and the second 0.01 s, then
0.3 ms. In a real-time flight the estimator and the controller loading theirs in the first
frames stalled the loop: largest frame period 0.87-1.10 s, 10-11 failsafe frames (3 flights;
with the warm-up 85-111 ms and 1-9 frames; issue 12). So each flight-computer node flies its
component once on ``warm_up_sample`` while it is configured. ``kernel_signatures`` lists what a
process has loaded (for the tests).
"""

from __future__ import annotations

import sys

import numpy as np

from f16_plant.sensors import IS, SAMPLE_NAMES

# A level-flight sensor sample, SI and rad, rounded from the 3 000 m / 190 m/s trim (sil_default's
# start): valid for every FCS input range; for loading kernels, never flown.
WARM_UP_SAMPLE = {
    "p_rps": 0.0, "q_rps": 0.0, "r_rps": 0.0, "fx_mps2": 0.30, "fy_mps2": 0.0, "fz_mps2": -9.78,
    "nz_g": 0.998, "vt_mps": 190.0, "qbar_pa": 16412.0, "ps_pa": 70121.0, "mach": 0.578,
    "alt_m": 3000.0, "alpha_rad": 0.0311, "beta_rad": 0.0, "phi_rad": 0.0, "theta_rad": 0.0311,
    "psi_rad": 0.0, "elevator_rad": -0.0260, "lef_rad": 0.0312,
}
WARM_UP_TRIM = {"elevator_rad": -0.0260, "throttle": 0.225}   # the same trim's elevator (rad), throttle


def warm_up_sample() -> np.ndarray:
    """``WARM_UP_SAMPLE`` as a sensor sample (``f16_plant.sensors.SAMPLE_NAMES`` order)."""
    s = np.empty(len(SAMPLE_NAMES))
    for n, v in WARM_UP_SAMPLE.items():
        s[IS[n]] = v
    return s


def kernel_signatures(prefix: str = "f16_") -> dict[str, tuple]:
    """{module.function: signatures loaded} of every numba dispatcher in the loaded modules
    whose name starts with ``prefix``."""
    from numba.core.registry import CPUDispatcher

    out = {}
    for name, mod in list(sys.modules.items()):
        if not name.startswith(prefix) or mod is None:
            continue
        for attr, obj in list(vars(mod).items()):
            if isinstance(obj, CPUDispatcher) and obj.__module__ == name:
                out[f"{name}.{attr}"] = tuple(str(s) for s in obj.signatures)
    return out
