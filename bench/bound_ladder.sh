#!/usr/bin/env bash
# Window propagation and the upper bound on mesh-size ladders (thesis 3.2/3.4, ch. 4): for each
# mesh and face count, run `bound` on both sides under each kernel and record the window
# counters and the seconds of each stage. Results go to bench/results/bound_ladder-<date>.tsv
# with the machine, compiler and commit. Not part of the test suite.
#   bench/bound_ladder.sh [max_faces_double] [max_faces_exact]
# Meshes: the synthetic roof (S off its symmetry lines: the exact kernel refuses exact ties it
# cannot afford to prove, which the centre line of this regular mesh produces), the hat, and
# the regular grid (32×32 = 2048 faces is one rung).
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
max_double=${1:-64000}
max_exact=${2:-8000}
mkdir -p bench/results
out="bench/results/bound_ladder-$(date -u +%Y%m%dT%H%M%S).tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench_header shape faces kernel side status seconds windows_s bound_s windows splits pseudo_sources faces_visited peak_windows U_points convex_corners > "$out"
run() {  # shape faces point direction width
  local shape=$1 faces=$2 point=$3 direction=$4 width=$5
  for kernel in double exact; do
    [ "$kernel" = exact ] && [ "$faces" -gt "$max_exact" ] && continue
    for side in 1 -1; do
      if $bin bound "$tmp/m.off" --kernel "$kernel" --point "$point" --direction "$direction" --width "$width" \
           --side "$side" -o "$tmp/b.json" > /dev/null 2> "$tmp/err.txt"; then
        python3 - "$tmp/b.json" "$shape" "$kernel" "$side" >> "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
s = d["stats"]
print("\t".join(str(x) for x in [sys.argv[2], d["mesh"]["faces"], sys.argv[3], sys.argv[4], d["status"],
      "%.4f" % s["seconds"], "%.4f" % s["seconds_windows"], "%.4f" % s["seconds_upper_bound"], s["windows"],
      s["splits"], s["pseudo_sources"], s["faces_visited"], s["peak_windows"], len(d["upper_bound"]),
      len(d["convex_corners"])]))
PY
      else
        printf "%s\t%s\t%s\t%s\trefused\t\t\t\t\t\t\t\t\t\t\n" "$shape" "$faces" "$kernel" "$side" >> "$out"
      fi
      echo "$shape $faces $kernel side $side: $(tail -1 "$out" | cut -f5,6) s" >&2
    done
  done
}
for faces in 1000 2000 4000 8000 16000 32000 64000; do
  [ "$faces" -gt "$max_double" ] && break
  $bin gen roof --faces "$faces" -o "$tmp/m.off" > /dev/null
  run roof "$faces" 2.1,3.05,0 1,0.1,0 0.1
done
for faces in 1000 2000 4000 8000 16000; do
  [ "$faces" -gt "$max_double" ] && break
  $bin gen hat --faces "$faces" -o "$tmp/m.off" > /dev/null
  run hat "$faces" 0.3,0.2,0.9 1,-0.5,0 0.15
done
$bin gen grid --faces 2048 -o "$tmp/m.off" > /dev/null
run grid 2048 0.5,0.41,0 1,0.13,0 0.1
echo "wrote $out"
