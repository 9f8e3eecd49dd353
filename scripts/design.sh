#!/usr/bin/env bash
# Regenerate the shipped gain schedule (src/f16_fcs/f16_fcs/config/gain_schedule.yaml) and the
# design report (docs/design_report/report.md + PNG) from the design configs. Extra arguments go to
# f16-design (see f16-design --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
./scripts/bootstrap.sh
exec .venv/bin/f16-design --jobs "${JOBS:-2}" --report-dir docs/design_report "$@"
