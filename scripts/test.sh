#!/usr/bin/env bash
# The whole test suite: lint (ruff) and every package's unit tests plus the integration tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
# ROS network rule for any test that starts a ROS process (none yet): loopback only.
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( ($$ % 100) + 1 ))}"
.venv/bin/ruff check .
.venv/bin/python -m pytest -q src tests "$@"
