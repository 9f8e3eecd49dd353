#!/usr/bin/env bash
# The default campaign (issue 14), the main job's companion: 1 000 dispersed 30-s flights over the
# envelope on a Dask LocalCluster (one worker per core) plus a worst-case search; writes the
# Parquet table, the HTML report and its PNGs under out/campaign/default/. Extra arguments go to
# f16-campaign (e.g. --scheduler tcp://HOST:8786, --samples 50, --fresh); re-running resumes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
exec .venv/bin/f16-campaign default "$@"
