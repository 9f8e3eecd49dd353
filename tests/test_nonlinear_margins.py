"""The linear margins hold on the nonlinear aircraft (issue 11): at three points of the flown
schedule the nonlinear loop (plant, sensors, 100 Hz law, 55 ms transport + the rest of the 80 ms)
stays stable at 0.8 x the predicted gain-increase margin and the predicted delay margin at the
actuator input, and goes unstable at 1.25 x. The prediction is the analysis model with the
schedule's interpolated law at the same point (``f16_design.clearance.analyse_flown``).

Stable: 0.3 g doublet, then Nz within 0.1 g of 1 g over the last 3 s of 20 s. Unstable: Nz off
1 g by more than 0.5 g over the last 3 s (a divergence into a surface-limited oscillation).
Measured here (2026-12-18): 0.8 x leaves at most 0.075 g, 1.25 x at least 1.09 g; gain-increase
margins 16.2-16.4 dB, delay margins 0.43-0.51 s."""

import logging

import numpy as np
import pytest
from f16_design.clearance import analyse_flown
from f16_design.config import load_design_config
from f16_design.grid import GridPoint
from f16_plant.atmosphere import isa1976
from f16_sim.runner import run
from f16_sim.scenario import parse

from f16_fcs import load_schedule
from f16_plant import nominal

POINTS = [(1524.0, 134.2), (4572.0, 152.4), (9144.0, 181.9)]


@pytest.fixture(scope="module")
def gs():
    return load_schedule()


@pytest.fixture(scope="module")
def margins(gs):
    cfg = load_design_config(actuator_bandwidth_rad_s=nominal().elevator.bandwidth_rad_s)
    out = {}
    for h, v in POINTS:
        fp = analyse_flown(gs, cfg, GridPoint(h, v / float(isa1976(h)[3]), 0.30, 1.0))
        out[(h, v)] = fp.analysis.margins["actuator"]
    return out


def late_deviation(gs, h, v, test) -> float:
    sc = parse({"schema_version": 1, "name": "margin", "duration_s": 20.0,
                "initial": {"altitude_m": h, "airspeed_mps": v, "xcg": 0.30},
                "inputs": [{"channel": "nz_cmd_g", "kind": "doublet", "start_s": 1.0, "duration_s": 1.0,
                            "amplitude": 0.3}],
                "test": test, "sensors": {"noise": False}})
    logging.disable(logging.WARNING)
    try:
        r = run(sc, gs)
    finally:
        logging.disable(logging.NOTSET)
    assert not r.aborted, r.aborted
    t, nz = r["t_s"], r["nz_g"]
    return float(np.max(np.abs(nz[t > t[-1] - 3.0] - 1.0)))


@pytest.mark.slow
@pytest.mark.parametrize(("h", "v"), POINTS)
@pytest.mark.parametrize("kind", ["gain", "delay"])
def test_stable_at_0_8_and_unstable_at_1_25_of_the_predicted_margin(gs, margins, h, v, kind):
    m = margins[(h, v)]
    assert 10.0 < m.gain_increase_db < 30.0 and 0.05 < m.delay_margin_s < 2.0

    def hook(f):
        return ({"gain_scale": float(10 ** (f * m.gain_increase_db / 20))} if kind == "gain"
                else {"extra_delay_s": float(f * m.delay_margin_s)})

    assert late_deviation(gs, h, v, hook(0.8)) < 0.1
    assert late_deviation(gs, h, v, hook(1.25)) > 0.5
