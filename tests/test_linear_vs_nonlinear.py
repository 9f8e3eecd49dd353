"""The nonlinear closed loop agrees with the linear analysis model for a small Nz step."""

import numpy as np
from f16_design.analysis import analyse
from f16_design.config import load_design_config
from f16_design.design import plant_at
from f16_design.grid import GridPoint
from f16_design.handling import n_alpha_g_per_rad
from f16_fcs.law_linear import LawPoint, linear_controller
from f16_plant.atmosphere import isa1976
from f16_sim.runner import run
from f16_sim.scenario import parse

from f16_fcs import load_schedule
from f16_plant import nominal

H, V, STEP = 4572.0, 152.4, 0.1


def test_small_step_matches_the_linear_prediction():
    """0.1 g step at 15 000 ft / 500 ft/s, no sensor noise: the true Nz increment of the
    nonlinear loop (plant, sensors with 20 ms latency, 100 Hz law, 55 ms transport) stays within
    0.01 g (10 % of the step) of the linear analysis model flying the same interpolated law,
    over the 4 s after the step. The tolerance covers the 100 Hz sample-and-hold and the split
    delay against a Pade-5 80 ms delay (a few 0.001 g in the rise), the aerodynamic and thrust
    nonlinearity over the 0.6 deg alpha change. The law measures Nz from the scheduled trim
    reading (0.997 g here), as the linear model does from the trim."""
    gs = load_schedule()
    cfg = load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    T, p, rho, a, _ = isa1976(H)
    mach, ps = V / float(a), float(p)
    _, plant, plant_an = plant_at(GridPoint(H, mach, 0.30, 1.0))
    law = LawPoint.from_schedule(gs.at(ps, mach, 0.30, 1.0), gs.constants)
    lin = analyse(plant_an, linear_controller(law), cfg.analysis,
                  n_alpha=n_alpha_g_per_rad(plant.a, V), speed_term_g_per_mps=cfg.speed_term_g_per_mps).step
    sc = parse({"schema_version": 1, "name": "small_step", "duration_s": 6.0,
                "initial": {"altitude_m": H, "airspeed_mps": V},
                "inputs": [{"channel": "nz_cmd_g", "kind": "step", "start_s": 1.0, "amplitude": STEP}],
                "sensors": {"noise": False}})
    r = run(sc, gs)
    t, nz = r["t_s"], r["nz_g"]
    base = np.mean(nz[(t > 0.8) & (t < 1.0)])
    k = (t >= 1.0) & (t <= 5.0)
    nl = nz[k] - base
    pred = STEP * np.interp(t[k] - 1.0, lin.t_s, lin.nz_g)
    assert np.max(np.abs(nl - pred)) < 0.01
    assert np.max(nl) > 0.09                    # the step is really followed
