"""Run metrics (``f16_sim.metrics``) measured against the right references."""

from f16_plant.atmosphere import isa1976
from f16_plant.params import nominal
from f16_sim.metrics import run_metrics
from f16_sim.runner import run
from f16_sim.scenario import parse


def test_the_tracking_error_is_measured_from_the_trim_reading():
    """Hands off at 8 200 m, M 0.50: the accelerometer reads (g(h)/g0) cos(alpha_trim), below 1 g
    in level flight, so Nz - 1 called 0.010 g of level flight a tracking error (measured
    2026-12-24). Measured from the first sample the error stays below 0.005 g, a tenth of the
    0.05 g tracking requirement."""
    v = 0.50 * float(isa1976(8200.0)[3])
    r = run(parse({"schema_version": 1, "name": "metrics_test", "duration_s": 3.0,
                   "initial": {"altitude_m": 8200.0, "airspeed_mps": v}, "inputs": [],
                   "sensors": {"noise": False}}))
    assert abs(r["nz_g"][0] - 1.0) > 0.01                       # the reading is not 1 g up here
    assert r["nz_g"][0] == r.trim["nz_g"]
    assert run_metrics(r, nominal().elevator.rate_rad_s)["max_abs_nz_error_g"] < 0.005
