#!/usr/bin/env bash
# The whole test suite: lint (ruff) and every package's unit tests plus the integration tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
# ROS network rule for every test that starts a ROS process: loopback only, own domain.
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export F16_REQUIRE_ROS=1   # a skipped test fails (conftest.py): CI never passes by skipping
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( ($$ % 100) + 1 ))}"
.venv/bin/ruff check .
# Every test that starts no ROS graph on two pytest-xdist workers, then the ROS flights one at a
# time with nothing beside them (conftest.py, F16_TEST_PART); both parts run, the worse status wins.
rest=0 ros=0
F16_TEST_PART=rest .venv/bin/python -m pytest -q -n 2 --dist loadgroup --durations=15 src tests "$@" || rest=$?
F16_TEST_PART=ros .venv/bin/python -m pytest -q --durations=15 src tests "$@" || ros=$?
exit $(( rest > ros ? rest : ros ))
