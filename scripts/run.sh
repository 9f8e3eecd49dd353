#!/usr/bin/env bash
# The main job: trim the F-16 at the default point (15 000 ft, 500 ft/s), fly 60 s open loop
# with an elevator doublet, print a summary and write out/open_loop.png. Extra arguments go to
# f16-open-loop (see --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/bootstrap.sh"
cd "$root"
exec .venv/bin/f16-open-loop "$@"
