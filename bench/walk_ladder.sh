#!/usr/bin/env bash
# Walk timing on mesh-size ladders (the source-geodesic stage, thesis 3.1/3.4): for each shape
# and face count, generate the mesh, trace the source geodesic under each kernel, and record
# seconds, points and degenerate events. Results go to bench/results/walk_ladder-<date>.tsv
# with the machine, compiler and commit beside them. Not part of the test suite.
#   bench/walk_ladder.sh [max_faces_double] [max_faces_exact]
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
max_double=${1:-256000}
max_exact=${2:-16000}
mkdir -p bench/results
out="bench/results/walk_ladder-$(date -u +%Y%m%dT%H%M%S).tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench_header shape faces kernel seconds points length degenerate_events > "$out"
for shape in roof hat grid; do
  for faces in 1000 2000 4000 8000 16000 32000 64000 128000 256000; do
    [ "$faces" -gt "$max_double" ] && break
    $bin gen "$shape" --faces "$faces" -o "$tmp/m.off" > /dev/null
    for kernel in double exact; do
      [ "$kernel" = exact ] && [ "$faces" -gt "$max_exact" ] && continue
      $bin walk "$tmp/m.off" --kernel "$kernel" --direction 1,0.35,0 -o "$tmp/w.json" > /dev/null
      python3 - "$tmp/w.json" "$shape" "$faces" "$kernel" >> "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
c = d["curves"][0]
print("\t".join([sys.argv[2], d["mesh"]["faces"].__str__(), sys.argv[4], "%.4f" % d["stats"]["seconds"],
                 str(len(c["segments"][0])), "%.6f" % c["length"], str(d["stats"]["degenerate_events"])]))
PY
      echo "$shape $faces $kernel: $(tail -1 "$out" | cut -f4) s" >&2
    done
  done
done
echo "wrote $out"
