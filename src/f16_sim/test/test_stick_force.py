"""The pilot's stick-force path: force (N, pull positive) / the schedule's gradient = the Nz
command, so a 5 lbf pull (22.24 N, MIL-F-8785C centre-stick gradient 5 lbf/g) flies exactly the
flight of a 1 g command."""

import numpy as np
import pytest
from f16_fcs.schedule import DEFAULT_SCHEDULE, load_schedule
from f16_sim.runner import run
from f16_sim.scenario import parse


def _scenario(channel: str, amplitude: float) -> dict:
    return {"schema_version": 1, "name": f"stick_{channel}", "duration_s": 3.0,
            "initial": {"altitude_m": 4572.0, "airspeed_mps": 152.4},
            "inputs": [{"channel": channel, "kind": "pulse", "start_s": 0.5, "duration_s": 1.5,
                        "amplitude": amplitude}],
            "sensors": {"noise": False}}


def test_a_stick_force_pull_flies_its_nz_command():
    gs = load_schedule(DEFAULT_SCHEDULE)
    per_g = gs.constants["stick_force_per_g_n"]
    assert per_g == pytest.approx(5.0 * 4.4482216, rel=1e-6)          # 5 lbf/g
    by_force = run(parse(_scenario("stick_force_n", 1.0 * per_g)), gs)
    by_nz = run(parse(_scenario("nz_cmd_g", 1.0)), gs)
    t = by_force["t_s"]
    held = (t > 0.6) & (t < 1.9)
    np.testing.assert_allclose(by_force["nz_cmd_g"][held], 1.0, atol=1e-12)
    np.testing.assert_allclose(by_force["nz_cmd_limited_g"], by_nz["nz_cmd_limited_g"], atol=1e-12)
    np.testing.assert_allclose(by_force["nz_g"], by_nz["nz_g"], atol=1e-9)
    np.testing.assert_allclose(by_force["elevator_cmd_rad"], by_nz["elevator_cmd_rad"], atol=1e-12)
