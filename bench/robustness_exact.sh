#!/usr/bin/env bash
# The exact kernel on the hard corpus (issue 21; README, "Robustness"): every shape of
# bench/robustness.sh at about 300 faces, δ 0.2, S from the bounding-box centre along x and
# along (1, 0.3, 0), under the exact kernel (two processes, one per side), `check` on every
# tiling written. Does the exact kernel tile what the double kernel tiles, and does it refuse
# anything as "exactly degenerate" on shapes without a symmetry (class exact-degenerate)?
# Results go to bench/results/robustness-exact-<date>.tsv. Not part of the test suite
# (minutes per case).
#   bench/robustness_exact.sh [faces]     (STRAIGHTSTRIP_CASE_SECONDS: per case, default 900)
set -euo pipefail
cd "$(dirname "$0")/.."
STRAIGHTSTRIP_TILE_ARGS="--kernel exact --jobs 2" STRAIGHTSTRIP_WIDTHS=0.2 \
  STRAIGHTSTRIP_DIRECTIONS="1,0,0 1,0.3,0" STRAIGHTSTRIP_POINTS=centre \
  STRAIGHTSTRIP_CASE_SECONDS=${STRAIGHTSTRIP_CASE_SECONDS:-900} STRAIGHTSTRIP_RESULTS_TAG=-exact \
  exec bench/robustness.sh "${1:-300}"
