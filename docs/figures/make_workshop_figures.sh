#!/usr/bin/env bash
# Regenerates the README's workshop pictures (README, "Workshop") from a built tree: the 2K
# hull tiled at δ = 0.1, its pieces on sheets and nested on 4.5 m planks, one sheet and the
# planks rendered to small PNGs with rsvg-convert (Debian's librsvg2-bin, .ci/install-deps).
# The cut files draw hairlines for the cutter; a style sheet widens them for the picture.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
$bin gen hull --faces 2000 -o "$out/hull.off" > /dev/null
$bin tile "$out/hull.off" --width 0.1 -o "$out/hull.json" > /dev/null 2>&1
$bin sheets "$out/hull.off" "$out/hull.json" -o "$out/workshop" --units mm --scale 1000 --sheet 4300x560 \
  --stock 4500 --kerf 4
printf 'g { stroke-width: 2.5px; }\n' > "$out/wide.css"
# The stern end of sheet 1 (its first 1.4 m), so that labels and marks can be read.
sed -e "s/width='4300mm'/width='1400mm'/" -e "s/viewBox='0 0 4300 /viewBox='0 0 1400 /" \
  "$out/workshop/sheet_01.svg" > "$out/sheet_01_stern.svg"
rsvg-convert -w 1000 -s "$out/wide.css" "$out/sheet_01_stern.svg" -o docs/figures/workshop_sheet.png
rsvg-convert -w 900 "$out/workshop/nesting.svg" -o docs/figures/workshop_nesting.png
echo "commit $(git rev-parse --short HEAD), $(date -u +%F): docs/figures/workshop_sheet.png, workshop_nesting.png"
