#!/usr/bin/env bash
# Regenerates the figures in paper_figures/out/ from a built tree (run ./setup.sh first).
# Each figure records the commit and command beside it (figures.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
out=paper_figures/out
mkdir -p "$out"
log="$out/figures.txt"
echo "commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $(date -u +%F)" > "$log"
run() { echo "+ $*" >> "$log"; "$@" >> "$log"; }

# Source geodesics on the synthetic roof (thesis Fig. 5.1 setting), double and exact.
run $bin gen roof --faces 4000 -o "$out/roof4k.off"
run $bin walk "$out/roof4k.off" --point 2,3,0 --direction 1,0.35,0 -o "$out/roof_walk.json"
run $bin walk "$out/roof4k.off" --point 2,3,0 --direction 1,0.35,0 --kernel exact -o "$out/roof_walk_exact.json"
python3 paper_figures/render.py "$out/roof4k.off" "$out/roof_walk.json" -o "$out/roof_source_geodesic.svg"

# A straightest geodesic on the hat: converges to a great circle (the sphere's geodesics).
run $bin gen hat --faces 4000 -o "$out/hat4k.off"
run $bin walk "$out/hat4k.off" --point 0.3,0.2,0.93 --direction 1,-0.5,0 -o "$out/hat_walk.json"
python3 paper_figures/render.py "$out/hat4k.off" "$out/hat_walk.json" -o "$out/hat_source_geodesic.svg"

# Straight strip tilings (thesis Figs. 1.1, 5.1, 5.5-5.6): the curves on the mesh, and each
# tiling's width profiles over δ-wide rectangles (`tile` writes them beside the JSON).
run $bin gen roof --faces 5000 --undulation 0.1 -o "$out/roof5k.off"
run $bin tile "$out/roof5k.off" --width 0.1 -o "$out/roof_tiling.json"
python3 paper_figures/render.py "$out/roof5k.off" "$out/roof_tiling.json" -o "$out/roof_tiling_curves.svg"
run $bin gen hull --faces 2000 -o "$out/hull2k.off"
run $bin tile "$out/hull2k.off" --width 0.1 -o "$out/hull_tiling.json"
python3 paper_figures/render.py "$out/hull2k.off" "$out/hull_tiling.json" -o "$out/hull_tiling_curves.svg"
run $bin gen fuselage --faces 2000 -o "$out/fuselage2k.off"
run $bin tile "$out/fuselage2k.off" --width 0.1 -o "$out/fuselage_tiling.json"
python3 paper_figures/render.py "$out/fuselage2k.off" "$out/fuselage_tiling.json" -o "$out/fuselage_tiling_curves.svg"
# The hemisphere (thesis Fig. 2.2): great arcs through S's poles, severed on one another near
# the poles (thesis 3.5), seen from above; and the roof with domes 0.2, severed (Fig. 5.1(b)).
run $bin gen hat --faces 2000 -o "$out/hat2k.off"
run $bin tile "$out/hat2k.off" --width 0.1 -o "$out/hat_tiling.json"
python3 paper_figures/render.py "$out/hat2k.off" "$out/hat_tiling.json" -o "$out/hat_tiling_curves.svg" --view top
# From the pole vertex along x, S runs along edges through a vertex on every ring: the arcs
# are severed where they cross S along an edge or at one of its vertices.
run $bin tile "$out/hat2k.off" --width 0.1 --point 0,0,1 --direction 1,0,0 -o "$out/hat_pole_tiling.json"
python3 paper_figures/render.py "$out/hat2k.off" "$out/hat_pole_tiling.json" -o "$out/hat_pole_tiling_curves.svg" --view top
run $bin gen roof --faces 2000 --undulation 0.2 -o "$out/roof2k_domes02.off"
run $bin tile "$out/roof2k_domes02.off" --width 0.1 -o "$out/roof_severed_tiling.json"
python3 paper_figures/render.py "$out/roof2k_domes02.off" "$out/roof_severed_tiling.json" \
  -o "$out/roof_severed_tiling_curves.svg"
echo "wrote $(ls "$out"/*.svg | tr '\n' ' ')"
