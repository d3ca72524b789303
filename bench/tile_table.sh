#!/usr/bin/env bash
# The thesis' Table 5.1 columns (faces, seconds, strips, material usage) for the generated
# meshes on a face-count ladder: `tile` with δ = 0.1 from the bounding-box centre along x
# (the default source), then `check` on every tiling written; severing is on (the hat needs
# it: the column severed_curves counts the severed curves). Optional exact-kernel rows use
# sources off the meshes' mirror planes (on a mirror plane every choice has its mirror
# twin, an exact tie that is real), each beside the double kernel's row for the same source.
# Results go to bench/results/tile_table-<date>.tsv with the machine, compiler and commit.
# Not part of the test suite (the 20K hull alone takes minutes). Exact rows run the two sides
# in two processes (--jobs 2); with STRAIGHTSTRIP_CHECKPOINTS=DIR set they also keep
# checkpoints there, one folder per row, so that a rung longer than one sitting (the 5K hat:
# hours) goes on where it stopped when the script is run again with the same binary
# (seconds_sides then adds up the time over all the runs; seconds is the last run's).
# STRAIGHTSTRIP_LADDER="5000 10000 20000 40000" replaces the double kernel's rungs (default
# 1K…20K) to fit the exponent further out; max_faces_double still trims them.
#   bench/tile_table.sh [max_faces_double] [max_faces_exact]
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
max_double=${1:-20000}
max_exact=${2:-2000}
ladder=${STRAIGHTSTRIP_LADDER:-1000 2000 5000 10000 20000}
for faces in $ladder; do
  [[ "$faces" =~ ^[1-9][0-9]*$ ]] || { echo "STRAIGHTSTRIP_LADDER: '$faces' is not a face count" >&2; exit 2; }
done
mkdir -p bench/results
out="bench/results/tile_table-$(date -u +%Y%m%dT%H%M%S).tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench_header mesh faces kernel status seconds strips usage worst_width_ratio check severed_curves windows \
  butterfly_windows areas_carried areas_summed seconds_sides worst_joint_ratio > "$out"
run() {  # label faces kernel gen-args -- tile-args
  local label=$1 faces=$2 kernel=$3
  shift 3
  local gen=() tile=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do gen+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  tile=("$@")
  if [ "$kernel" = exact ]; then
    tile+=(--jobs 2)
    if [ -n "${STRAIGHTSTRIP_CHECKPOINTS:-}" ]; then
      tile+=(--checkpoint "$STRAIGHTSTRIP_CHECKPOINTS/$(echo "$label" | tr -c 'a-zA-Z0-9\n' _)-$faces")
    fi
  fi
  $bin gen "${gen[@]}" --faces "$faces" -o "$tmp/m.off" > /dev/null
  if $bin tile "$tmp/m.off" --kernel "$kernel" --width 0.1 "${tile[@]}" -o "$tmp/t.json" > /dev/null 2> "$tmp/err.txt"; then
    local check=pass
    $bin check "$tmp/m.off" "$tmp/t.json" > "$tmp/check.txt" 2>&1 || check=fail
    python3 - "$tmp/t.json" "$tmp/check.txt" "$label" "$kernel" "$check" >> "$out" <<'PY'
import json, re, sys
t = json.load(open(sys.argv[1]))
s = t["stats"]
report = open(sys.argv[2]).read()
worst = re.search(r"worst d/δ = ([0-9.]+)", report)
joints = re.search(r"worst d/δ there ([0-9.]+)", report)
print("\t".join(str(x) for x in [sys.argv[3], t["mesh"]["faces"], sys.argv[4], "tiled", "%.2f" % s["seconds"],
      len(t["strips"]), "%.4f" % t["material_usage"], worst.group(1) if worst else "", sys.argv[5],
      s.get("severed_curves", ""), s["windows"],
      s.get("butterfly_windows", ""), s.get("areas_carried", ""), s.get("areas_summed", ""),
      "%.2f" % s["seconds_tiling_sides"] if "seconds_tiling_sides" in s else "",
      joints.group(1) if joints else ""]))
PY
  else
    printf "%s\t%s\t%s\tfailed: %s\n" "$label" "$faces" "$kernel" "$(tail -1 "$tmp/err.txt" | cut -c1-200)" >> "$out"
  fi
  echo "$label $faces $kernel: $(tail -1 "$out" | cut -f4-8)" >&2
}
for faces in $ladder; do
  [ "$faces" -gt "$max_double" ] && continue
  run "roof (domes 0.1)" "$faces" double roof --undulation 0.1
  run "roof (domes 0.03)" "$faces" double roof --undulation 0.03
  # Higher domes sever (thesis Fig. 5.1's transition): the width bound at joints is tested here.
  run "roof (domes 0.15)" "$faces" double roof --undulation 0.15
  run "roof (domes 0.3)" "$faces" double roof --undulation 0.3
  run "ship hull" "$faces" double hull
  run "fuselage" "$faces" double fuselage
  run "hat" "$faces" double hat
  # From the pole vertex S runs along edges: severing cuts where neighbours cross it there.
  run "hat from its pole vertex" "$faces" double hat -- --point 0,0,1 --direction 1,0,0
done
for faces in 1000 2000 5000; do
  [ "$faces" -gt "$max_exact" ] && continue
  for kernel in exact double; do
    run "roof (domes 0.03), S off-axis" "$faces" $kernel roof --undulation 0.03 -- --point 1.7,2.23,0 --direction 1,0.05,0
    run "roof (domes 0.1), S off-axis" "$faces" $kernel roof --undulation 0.1 -- --point 1.7,2.23,0 --direction 1,0.05,0
    run "ship hull, S off-axis" "$faces" $kernel hull -- --point 1.7,0.23,-0.3 --direction 1,0.05,0
    run "fuselage, S off-axis" "$faces" $kernel fuselage -- --point 1.7,0.13,0.05 --direction 1,0.05,0.02
    # Off the hat's mirror planes: from its pole along x curve 1 is its own mirror image, and
    # the 5K hat's perpendicular there runs exactly along a mirror edge (a real exact tie).
    run "hat, off the mirror planes" "$faces" $kernel hat -- --point 0.11,0.05,0.99 --direction 1,0.07,0
  done
done
# The thesis' O(n^1.5) claim (3.4, Fig. 5.7), measured: per mesh, the least-squares exponent
# b of seconds ∝ faces^b over the double kernel's tiled rungs (three or more), appended to
# the results as comment lines.
python3 - "$out" <<'PY' | tee -a "$out" >&2
import math, sys
rows = {}
for line in open(sys.argv[1]):
    f = line.rstrip("\n").split("\t")
    if line.startswith("#") or len(f) < 5 or f[3] != "tiled" or f[2] != "double":
        continue
    rows.setdefault(f[0], []).append((int(f[1]), float(f[4])))
for label, pts in rows.items():
    pts = [(n, t) for n, t in pts if t > 0]
    if len(pts) < 3:
        continue
    xs = [math.log(n) for n, _ in pts]
    ys = [math.log(t) for _, t in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    print("# fit: %s, double: seconds ~ faces^%.2f over %d..%d faces (%d rungs)"
          % (label, b, min(n for n, _ in pts), max(n for n, _ in pts), len(pts)))
PY
echo "wrote $out" >&2
