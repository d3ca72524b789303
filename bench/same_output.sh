#!/usr/bin/env bash
# Writes every file a set of runs produces, so that two builds of the program can be compared
# byte for byte (a change that means to keep behaviour keeps these files): the double
# kernel's 1K-10K rungs of tile_table.sh, the 288-face hat off its mirror planes and the 1K
# fuselage under the exact kernel, and every degeneracy case under both kernels. Measurements
# (the fields "seconds*" and "peak_*") are removed from the JSON files; nothing else is touched.
#   STRAIGHTSTRIP_BIN=build/straightstrip bench/same_output.sh OUTDIR [quick]
#   diff -r BEFORE AFTER    # or cmp file by file
# "quick" leaves out the 5K and 10K rungs and the exact rows (a few seconds instead of
# about twenty minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
bin=$(realpath "${STRAIGHTSTRIP_BIN:-build/straightstrip}")
out=${1:?usage: bench/same_output.sh OUTDIR [quick]}
quick=${2:-}
mkdir -p "$out"
out=$(realpath "$out")

run() {  # name command args... (the output goes to $out/name.json and its siblings)
  local name=$1
  shift
  local status=0
  "$bin" "$@" -o "$out/$name.json" > /dev/null 2> "$out/$name.stderr" || status=$?
  echo "$status" > "$out/$name.status"
  # The progress line carries times: keep only the lines that say what failed.
  grep -Ev '^straightstrip: (side -?1: )?strip [0-9]+ of about [0-9]+, [0-9]+ s elapsed$' "$out/$name.stderr" > "$out/$name.err" || true
  rm -f "$out/$name.stderr"
  [ -f "$out/$name.json" ] && strip_measurements "$out/$name.json"
  echo "$name: exit $status" >&2
}

rungs="1000 2000"
[ -z "$quick" ] && rungs="1000 2000 5000 10000"
for faces in $rungs; do
  for spec in "roof01:roof --undulation 0.1" "roof003:roof --undulation 0.03" "hull:hull" "fuselage:fuselage" \
              "hat:hat" "hatpole:hat"; do
    label=${spec%%:*}
    read -r -a gen <<< "${spec#*:}"
    "$bin" gen "${gen[@]}" --faces "$faces" -o "$out/mesh-$label-$faces.off" > /dev/null
    extra=()
    [ "$label" = hatpole ] && extra=(--point 0,0,1 --direction 1,0,0)
    run "tile-$label-$faces" tile "$out/mesh-$label-$faces.off" --width 0.1 "${extra[@]}"
  done
done

if [ -z "$quick" ]; then
  "$bin" gen hat --faces 288 -o "$out/mesh-hat-288.off" > /dev/null
  run tile-hat-288-exact tile "$out/mesh-hat-288.off" --kernel exact --width 0.1 --jobs 2 \
    --point 0.11,0.05,0.99 --direction 1,0.07,0
  "$bin" gen fuselage --faces 1000 -o "$out/mesh-fuselage-1000x.off" > /dev/null
  run tile-fuselage-1000-exact tile "$out/mesh-fuselage-1000x.off" --kernel exact --width 0.1 --jobs 2 \
    --point 1.7,0.13,0.05 --direction 1,0.05,0.02
fi

for dir in degeneracy_cases/[0-9]*/; do
  case=$(basename "$dir")
  args=$(python3 - "$dir/case.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
a = [c["command"], "MESH", "--point", ",".join(c["point"]), "--direction", ",".join(c["direction"])]
if "width" in c: a += ["--width", c["width"]]
if "side" in c: a += ["--side", str(c["side"])]
print(" ".join(a))
PY
)
  read -r -a argv <<< "${args//MESH/$dir/mesh.off}"
  for kernel in double exact; do
    run "case-$case-$kernel" "${argv[@]}" --kernel "$kernel"
  done
done
rm -f "$out"/mesh-*.off
# Files name the output folder (the mesh's path, the SVG titles): write it as OUT, so that two
# folders compare equal.
grep -rl -- "$out" "$out" | xargs -r sed -i "s|$out|OUT|g"
echo "wrote $out" >&2
