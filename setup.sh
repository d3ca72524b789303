#!/usr/bin/env bash
# README command 1: install what is missing, configure, build, and run the main job on the
# built-in default mesh (the synthetic roof). Idempotent; fast when nothing changed.
set -euo pipefail
cd "$(dirname "$0")"
bash .ci/install-deps
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" --target straightstrip
mkdir -p out
./build/straightstrip tile -o out/tiling.json
./build/straightstrip check out/default_roof.off out/tiling.json
echo "open out/default_roof.off with out/tiling.obj in MeshLab or Blender to see the curves, and out/tiling.svg for the strips' widths"
