#!/usr/bin/env bash
# The main job: the default SIL flight (sil_default: trimmed start, Nz steps, a 4 g pull-up, the
# AoA vane stuck mid-pull-up and the estimator taking over) through the ROS 2 graph, each node its
# own process (plant, estimator, controller, scenario, recorder) on loopback only, with the shipped
# gain schedule; writes the rosbag2 (MCAP) bag, flight.png, summary.md and metrics.json to
# out/sil/sil_default/. Extra arguments go to f16-sil (see --help), e.g.
#   ./scripts/run.sh nz_step_15kft_500fps --mode realtime
# The offline runner flies every shipped scenario with: .venv/bin/f16-scenario --all
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
exec .venv/bin/f16-sil "$@"
