#!/usr/bin/env bash
# The main job: build what is not up to date, then run the seed paper's scene (an ice block at
# 0 C melting on a plate at 20 C, 2D cross-section) on 2 MPI ranks and make its figures.
# Output: out/ice-block/ (log, dumps, fig1..fig5 PNGs, summary.txt, summary.json).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
"$SDPD_ROOT/scripts/build.sh"
out="$SDPD_ROOT/out/ice-block"
mkdir -p "$out"
sdpdmelt run "$SDPD_ROOT/examples/ice-block/in.ice-block" --np 2 --workdir "$out"
sdpdmelt plot "$out"
say "main job done: figures (fig1_width.png ... fig5_energy.png) and summary.txt in $out"
