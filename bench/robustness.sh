#!/usr/bin/env bash
# The robustness ladder (README, "Robustness"): does `tile` finish on the meshes a user brings? Every
# shape of the hard corpus (gen: paraboloid, mushroom, terrain, lshape, scan, refined) and the
# taller hat, at about 2K faces, × 4 widths × 4 directions × 2 points, double kernel; `check`
# on every tiling written. One row per case:
#   status   tiled | refused-self-crossing (S crosses itself: the walk's WalkError) |
#            failed | timeout (more than STRAIGHTSTRIP_CASE_SECONDS, default 600, of wall time)
#   class    for a failure, from its message: boundary (class 1, "no valid candidate ...
#            beyond curve k" with no severed piece cut at S: the last curves of a side, near
#            the boundary), pocket (class 2, the same refusal where severing cut pieces at S
#            and none made a valid piece: chains closing round a pocket), self-crossing,
#            timeout, other (the message's first words follow in the error column)
#   seconds  the tile run's wall time; usage the tiling's material usage; check pass | fail
# The two points are the bounding-box centre (tile's default) and the centroid of face
# ⌊0.37 F⌋, off the shapes' mirror planes. The summary line closes the file as a comment:
# "tiled N of M, check passes on all tiled" (or how many fail check), with the counts by
# status and class. Results go to bench/results/robustness-<date>.tsv with the machine,
# compiler and commit. Not part of the test suite (over an hour on 2 cores); the ctest
# tests/cli/robustness_subset.sh runs a few ~300-face cases that tile.
# The exact kernel's small run (issue 21: the corpus at ~300 faces, one width, two directions)
# is this script with STRAIGHTSTRIP_TILE_ARGS="--kernel exact --jobs 2", one width, two
# directions and the centre point: bench/robustness_exact.sh. A refusal of an exactly
# degenerate configuration has its own class, exact-degenerate.
#   bench/robustness.sh [faces]            (STRAIGHTSTRIP_BIN: the binary; default build/straightstrip)
#   bench/robustness.sh --summary FILE    (the summary of a run stopped early)
# STRAIGHTSTRIP_TILE_ARGS: more `tile` options for every case (e.g. --fallback); the subsets by
# STRAIGHTSTRIP_SHAPES, _WIDTHS, _DIRECTIONS, _POINTS below.
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
# The closing comment lines: "tiled N of M, check passes on all tiled" (or how many fail
# check), the counts by outcome and per shape. `bench/robustness.sh --summary FILE` appends
# them to the file of a run that was stopped before its end.
summary() {
  python3 - "$1" <<'PY' | tee -a "$1" >&2
import collections, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if not l.startswith("#")][1:]
tiled = [r for r in rows if r[5] == "tiled"]
failing = sum(1 for r in tiled if r[9] != "pass")
by_class = collections.Counter(r[6] or r[5] for r in rows)
print("# tiled %d of %d, %s" % (len(tiled), len(rows),
      "check passes on all tiled" if failing == 0 else "check fails on %d of the tiled" % failing))
print("# by outcome: " + ", ".join("%s %d" % kv for kv in sorted(by_class.items())))
for shape in dict.fromkeys(r[0] for r in rows):
    mine = [r for r in rows if r[0] == shape]
    print("# %s: tiled %d of %d" % (shape, sum(1 for r in mine if r[5] == "tiled"), len(mine)))
PY
}
if [ "${1:-}" = --summary ]; then
  [ -f "${2:-}" ] || { echo "--summary needs a results file" >&2; exit 2; }
  summary "$2"
  exit 0
fi
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
faces=${1:-2000}
[[ "$faces" =~ ^[1-9][0-9]*$ ]] || { echo "faces: '$faces' is not a face count" >&2; exit 2; }
case_seconds=${STRAIGHTSTRIP_CASE_SECONDS:-600}
shapes=${STRAIGHTSTRIP_SHAPES:-paraboloid mushroom terrain lshape scan refined taller_hat}
widths=${STRAIGHTSTRIP_WIDTHS:-0.05 0.1 0.2 0.3}
directions=${STRAIGHTSTRIP_DIRECTIONS:-1,0,0 0,1,0 1,1,0 1,0.3,0}
points=${STRAIGHTSTRIP_POINTS:-centre face}
read -r -a tile_args <<< "${STRAIGHTSTRIP_TILE_ARGS:-}"
mkdir -p bench/results
out="bench/results/robustness${STRAIGHTSTRIP_RESULTS_TAG:-}-$(date -u +%Y%m%dT%H%M%S).tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench_header shape faces width direction point status class seconds usage check error > "$out"
echo "# tile arguments beyond --width, --direction and --point: ${tile_args[*]:-(none)}" >> "$out"
# The centroid of face ⌊0.37 F⌋ of an OFF file, as x,y,z.
off_point() {
  python3 - "$1" <<'PY'
import sys
tokens = [l.split('#')[0].split() for l in open(sys.argv[1])]
tokens = [t for t in tokens if t]
nv, nf = int(tokens[1][0]), int(tokens[1][1])
points = [[float(x) for x in t[:3]] for t in tokens[2:2 + nv]]
face = [int(v) for v in tokens[2 + nv + int(0.37 * nf)][1:4]]
print(",".join(repr(sum(points[v][k] for v in face) / 3) for k in range(3)))
PY
}
classify() {  # stderr file -> class
  local err=$1
  if grep -q "crosses itself\|passes through vertex .* twice" "$err"; then echo self-crossing
  elif grep -q "exactly degenerate" "$err"; then echo exact-degenerate
  elif grep -q "no valid candidate neighbour" "$err"; then
    if grep -qE "traced again, [1-9][0-9]* crossed S and were cut there" "$err"; then echo pocket; else echo boundary; fi
  else echo other; fi
}
# Every shape's mesh and second point first; then the cases with the shape innermost, so
# that a run stopped early still covers every shape.
declare -A second_point faces_of
for shape in $shapes; do
  $bin gen "$shape" --faces "$faces" -o "$tmp/$shape.off" > /dev/null
  faces_of[$shape]=$(sed -n 2p "$tmp/$shape.off" | cut -d' ' -f2)
  second_point[$shape]=$(off_point "$tmp/$shape.off")
done
for point_kind in $points; do
  for width in $widths; do
    for direction in $directions; do
      for shape in $shapes; do
        mesh="$tmp/$shape.off"
        point=centre
        args=(--width "$width" --direction "$direction" "${tile_args[@]}")
        if [ "$point_kind" = face ]; then point=${second_point[$shape]}; args+=(--point "$point"); fi
        rm -f "$tmp/t.json"
        start=$(date +%s.%N)
        rc=0
        timeout "$case_seconds" $bin tile "$mesh" "${args[@]}" -o "$tmp/t.json" > /dev/null 2> "$tmp/err.txt" || rc=$?
        seconds=$(python3 -c "import sys; print('%.2f' % (float(sys.argv[2]) - float(sys.argv[1])))" "$start" "$(date +%s.%N)")
        status=tiled class="" usage="" check="" error=""
        if [ "$rc" -eq 0 ]; then
          usage=$(python3 -c "import json, sys; print('%.4f' % json.load(open(sys.argv[1]))['material_usage'])" "$tmp/t.json")
          check=pass
          $bin check "$mesh" "$tmp/t.json" > "$tmp/check.txt" 2>&1 || check=fail
        elif [ "$rc" -eq 124 ]; then
          status=timeout class=timeout
        else
          class=$(classify "$tmp/err.txt")
          if [ "$class" = self-crossing ]; then status=refused-self-crossing; else status=failed; fi
          error=$(tail -1 "$tmp/err.txt" | sed 's/^straightstrip: error: //' | cut -c1-160 | tr '\t' ' ')
        fi
        printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n" "$shape" "${faces_of[$shape]}" "$width" "$direction" \
          "$point" "$status" "$class" "$seconds" "$usage" "$check" "$error" >> "$out"
        echo "$shape w=$width d=$direction p=$point: $status $class ${seconds}s $check" >&2
      done
    done
  done
done
summary "$out"
echo "wrote $out" >&2
