#!/usr/bin/env bash
# The main job: build what is not up to date, then run the heat-conduction example (two
# materials in contact) on 2 MPI ranks and compare it with the analytic solution.
# Output: out/heat-conduction/ (log.heat-conduction, profile.dump, profile.png).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$SDPD_ROOT/scripts/build.sh"
out="$SDPD_ROOT/out/heat-conduction"
mkdir -p "$out"
sdpdmelt run "$SDPD_ROOT/examples/heat-conduction/in.heat-conduction" --np 2 --workdir "$out"
python "$SDPD_ROOT/examples/heat-conduction/analyse.py" "$out"
say "main job done: results in $out"
