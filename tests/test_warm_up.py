"""The flight computer's nodes load their compiled kernels while they are configured, not in a
flight's first frames (``f16_plant.warm``; issue 12: the loads stalled real-time flights for
0.7-0.8 s). Each check runs in a fresh interpreter, where nothing is loaded yet."""

import json
import os
import subprocess
import sys

import pytest
from f16_plant.threads import THREAD_ENV

# After the warm-up, fly the component at another condition, as a flight would, and list the
# kernel signatures that the flight loaded on top of the warm-up's.
SCRIPT = r"""
import json, sys
from f16_plant.warm import kernel_signatures, warm_up_sample
which, warm = sys.argv[1], sys.argv[2] == "1"
s = warm_up_sample()
s[1], s[12] = 0.04, 0.06          # q (rad/s) and the vane alpha (rad): not the warm-up's values
if which == "fcs":
    from f16_fcs import load_schedule
    from f16_fcs.fcs import FlightControlSystem, PilotInput, warm_up
    gs = load_schedule()
    if warm:
        warm_up(gs)
    before = kernel_signatures()
    fcs = FlightControlSystem(gs, xcg=0.33, weight_factor=1.1)
    fcs.engage(s, elevator_rad=-0.02, throttle=0.3)
    for _ in range(30):
        fcs.step(s, PilotInput(nz_cmd_g=2.0, throttle=0.3))
else:
    from f16_estimator.estimator import AoaEstimator, load_estimator_settings, warm_up
    from f16_plant.params import nominal
    if warm:
        warm_up()
    before = kernel_signatures()
    est = AoaEstimator(load_estimator_settings(), 0.01, nominal().with_xcg(0.35))
    for _ in range(5):
        est.step(s)
after = kernel_signatures()
print(json.dumps(sorted(k for k, v in after.items() if before.get(k) != v)))
"""


def newly_loaded(which: str, warm: bool) -> list[str]:
    env = dict(os.environ) | THREAD_ENV
    out = subprocess.run([sys.executable, "-c", SCRIPT, which, "1" if warm else "0"], env=env,
                         capture_output=True, text=True, timeout=600, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


@pytest.mark.parametrize("which", ["fcs", "estimator"])
def test_warm_up_loads_every_kernel_a_flight_calls(which):
    """After ``warm_up`` a flight at another condition loads no compiled kernel; without it the
    same flight loads the component's kernels (the check can fail)."""
    assert newly_loaded(which, warm=True) == []
    cold = newly_loaded(which, warm=False)
    want = {"fcs": "f16_fcs.compiled_schedule.interpolate",
            "estimator": "f16_estimator.model_aoa.solve_model_aoa"}
    assert want[which] in cold, cold


NODE_SCRIPT = r"""
import json, sys
import rclpy
from f16_plant.warm import kernel_signatures
rclpy.init()
if sys.argv[1] == "controller":
    from f16_nodes.controller_node import ControllerNode as cls
else:
    from f16_nodes.estimator_node import EstimatorNode as cls
node = cls()                      # autostart: configured and activated, no flight yet
print(json.dumps(sorted(k for k, v in kernel_signatures().items() if v)))
node.destroy_node()
rclpy.shutdown()
"""


@pytest.mark.parametrize("node, kernel", [("controller", "f16_fcs.compiled_schedule.interpolate"),
                                          ("estimator", "f16_estimator.model_aoa.solve_model_aoa")])
def test_the_flight_computer_nodes_load_their_kernels_when_configured(ros_env, node, kernel):
    """A configured controller / estimator node (no trim, no frame yet) has its component's
    kernels loaded."""
    pytest.importorskip("rclpy")
    out = subprocess.run([sys.executable, "-c", NODE_SCRIPT, node], env=ros_env | THREAD_ENV,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    assert kernel in json.loads(out.stdout.strip().splitlines()[-1])
