#!/usr/bin/env bash
# The main job: fly the default scenario set offline (nonlinear F-16 + sensors with latency +
# the scheduled EMF flight control law with the shipped gain schedule), write time histories,
# plots and the metrics table to out/scenarios/. Extra arguments go to f16-scenario (see --help),
# e.g. ./scripts/run.sh nz_step_15kft_500fps   to fly one scenario instead of all.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
exec .venv/bin/f16-scenario "$@"
