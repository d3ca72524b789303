#!/usr/bin/env bash
# Two or more builds of the program on the same bench meshes, one after the other per mesh in
# the same minutes, beside one CGAL SMSP field (bench/smsp_field) per mesh: user, system and
# wall seconds and peak RSS per run (/usr/bin/time), the load average before each run (the
# machine is shared: CPU seconds compare better than wall seconds), the wall ratio to the
# field, and whether each tiling equals the first build's but for its measurements (the
# fields "seconds*" and "peak_*", as bench/same_output.sh compares them).
#   bench/builds_side_by_side.sh OUT.tsv LABEL=BIN LABEL=BIN ...
# STRAIGHTSTRIP_RUNS="hat:5000 roof:20000" replaces the meshes (generator:faces); extra tile
# arguments go in STRAIGHTSTRIP_TILE_ARGS (default: --width 0.1, all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
out=${1:?usage: bench/builds_side_by_side.sh OUT.tsv LABEL=BIN...}
shift
[ $# -ge 1 ] || { echo "give at least one LABEL=BIN" >&2; exit 2; }
runs=${STRAIGHTSTRIP_RUNS:-hat:5000 roof:20000 hull:10000 fuselage:10000}
read -r -a tile_args <<< "${STRAIGHTSTRIP_TILE_ARGS:---width 0.1}"
bin=${1#*=}
field=${STRAIGHTSTRIP_SMSP:-build/bench/smsp_field}
[ -x "$field" ] || { echo "no $field: build the bench target smsp_field" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench_header mesh faces build load1 user_s system_s cpu_s peak_rss_mb wall_s smsp_s wall_ratio same_as_first > "$out"
for run in $runs; do
  mesh=${run%%:*} faces=${run#*:}
  build/straightstrip gen "$mesh" --faces "$faces" -o "$tmp/m.off" > /dev/null
  read -r smsp _ < <("$field" "$tmp/m.off")
  first=
  for spec in "$@"; do
    label=${spec%%=*} b=${spec#*=}
    load=$(cut -d' ' -f1 /proc/loadavg)
    status=0
    /usr/bin/time -f "%U %S %M %e" -o "$tmp/time.txt" "$b" tile "$tmp/m.off" "${tile_args[@]}" -o "$tmp/t.json" \
      > /dev/null 2> "$tmp/err.txt" || status=$?
    read -r user sys rss wall < <(tail -1 "$tmp/time.txt")
    same=-
    if [ "$status" -eq 0 ]; then
      strip_measurements "$tmp/t.json" "$tmp/$label.json"
      if [ -z "$first" ]; then first=$label; same=first; elif cmp -s "$tmp/$first.json" "$tmp/$label.json"; then same=yes; else same=NO; fi
    else
      same="exit $status"
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%.2f\t%.0f\t%s\t%s\t%.1f\t%s\n' "$mesh" "$faces" "$label" "$load" "$user" "$sys" \
      "$(echo "$user + $sys" | bc)" "$(echo "$rss / 1024" | bc -l)" "$wall" "$smsp" "$(echo "$wall / $smsp" | bc -l)" "$same" >> "$out"
    tail -1 "$out" >&2
  done
done
echo "wrote $out" >&2
