"""The plant node's parameters (start-only, with their ranges): declared on the node at
configure, validated, returned as one namespace. The flight's own settings (initial condition,
duration, step, seed, noise) are read again when the flight starts (``PlantNode._start``): the
scenario node may set them before."""

from __future__ import annotations

from types import SimpleNamespace

from f16_plant.input_models import IC_RANGES, MAX_FLIGHT_S

from f16_nodes.injection import TRANSPORT_FAULTS, parse_dispersion, parse_faults, transport_settings
from f16_nodes.node_util import NodeStartError, declare

FLIGHT_SETTINGS = (*IC_RANGES, "duration_s", "plant_dt_s", "sensor_seed", "sensor_noise")


def declare_plant(node) -> SimpleNamespace:
    """Declare every plant parameter on ``node``; ``NodeStartError`` names a bad one."""
    mode = declare(node, "mode", "lockstep", "lockstep (waits for each command) | realtime")
    if mode not in ("lockstep", "realtime"):
        raise NodeStartError(f"parameter mode must be 'lockstep' or 'realtime', got {mode!r}")
    declare(node, "duration_s", 20.0, "flight duration (s)", lo=0.01, hi=MAX_FLIGHT_S)
    for k, (v, lo, hi, desc) in IC_RANGES.items():
        declare(node, k, v, desc, lo=lo, hi=hi)
    declare(node, "plant_dt_s", 0.005, "integration step (s)", lo=0.001, hi=0.01)
    declare(node, "sensor_seed", 0, "sensor noise seed", lo=0, hi=2**31 - 1)
    declare(node, "sensor_noise", True, "sensor noise on")
    try:
        rf = transport_settings({k: declare(node, k, *vd) for k, vd in TRANSPORT_FAULTS.items()})
        faults = parse_faults(declare(node, "faults", "[]", "sensor faults: YAML list (scenario)"))
        disp = parse_dispersion(declare(node, "uncertainty", "{}", "model dispersion (scenario)"))
    except ValueError as e:
        raise NodeStartError(str(e)) from None
    return SimpleNamespace(
        mode=mode, rf=rf, faults=faults, disp=disp,
        frame_s=declare(node, "frame_s", 0.01, "control frame (s), the FCS period", lo=0.001, hi=0.1),
        ready=declare(node, "ready_subscriptions", "", "comma-separated topic:count subscribed to start"),
        resend_s=declare(node, "clock_resend_s", 0.05, "lockstep /clock re-send (wall s)", lo=0.005, hi=1.0),
        exit_when_done=declare(node, "exit_when_done", False, "exit the process when the flight ends"),
        stats_file=declare(node, "stats_file", "", "JSON file for the timing statistics at exit"),
    )
