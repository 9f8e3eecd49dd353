#!/usr/bin/env bash
# Regenerate the shipped gain schedule (src/f16_fcs/f16_fcs/config/gain_schedule.yaml) and the
# design report (docs/design_report/report.md + PNG) from the design configs, then clear the
# schedule between the nodes (f16-clear: docs/clearance/clearance.md, .csv, maps). Extra
# arguments go to f16-design (see f16-design --help). Exit status: f16-clear's (1 when a sampled
# point misses a requirement; the report lists it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
./scripts/bootstrap.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
.venv/bin/f16-design --jobs "${JOBS:-2}" --report-dir docs/design_report "$@"
exec .venv/bin/f16-clear --jobs "${JOBS:-2}" --out docs/clearance
