#!/usr/bin/env bash
# A whole tiling's time beside one geodesic field's on the same mesh: per bench mesh (roof,
# hull, fuselage, hat) and rung, `tile` with δ = 0.1 from the default source (all cores,
# --jobs default) and, in the same run, bench/smsp_field (CGAL's Surface_mesh_shortest_path
# from the face nearest the bounding-box centre, every vertex queried). Writes both times,
# their ratio and the tiling's peak memory per mesh to bench/results/versus_smsp-<date>.tsv,
# then per mesh the least-squares exponents b of seconds ∝ faces^b (tiling and field) over
# its tiled rungs. The thesis' Table 5.1 times (2.6 GHz Pentium 4) are in README.md beside it.
# STRAIGHTSTRIP_LADDER="1000 2000 5000" replaces the rungs; STRAIGHTSTRIP_MESHES="roof hat"
# keeps some meshes.
#   bench/versus_smsp.sh
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib.sh
bin=${STRAIGHTSTRIP_BIN:-build/straightstrip}
field=${STRAIGHTSTRIP_SMSP:-$(dirname "$bin")/bench/smsp_field}
ladder=${STRAIGHTSTRIP_LADDER:-1000 2000 5000 10000 20000}
meshes=${STRAIGHTSTRIP_MESHES:-roof hull fuselage hat}
for faces in $ladder; do
  [[ "$faces" =~ ^[1-9][0-9]*$ ]] || { echo "STRAIGHTSTRIP_LADDER: '$faces' is not a face count" >&2; exit 2; }
done
[ -x "$field" ] || { echo "no $field: build the bench target smsp_field" >&2; exit 2; }
mkdir -p bench/results
out="bench/results/versus_smsp-$(date -u +%Y%m%dT%H%M%S).tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  # Wall times on a shared machine: the load says how much of them was others' (the ratio,
  # made in the same minutes, suffers less).
  echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
  bench_header mesh faces status tile_seconds smsp_seconds ratio strips usage tile_peak_mb
} > "$out"
for mesh in $meshes; do
  for faces in $ladder; do
    "$bin" gen "$mesh" --faces "$faces" -o "$tmp/m.off" > /dev/null
    status=tiled
    start=$(date +%s.%N)
    /usr/bin/time -f %M -o "$tmp/rss.txt" "$bin" tile "$tmp/m.off" --width 0.1 -o "$tmp/t.json" > /dev/null 2> "$tmp/err.txt" ||
      status=failed
    tile_seconds=$(echo "$(date +%s.%N) - $start" | bc)
    read -r smsp_seconds _ < <("$field" "$tmp/m.off")
    python3 - "$tmp/t.json" "$mesh" "$faces" "$status" "$tile_seconds" "$smsp_seconds" "$(tail -1 "$tmp/rss.txt")" >> "$out" <<'PY'
import json, sys
path, mesh, faces, status, tile, smsp, rss_kb = sys.argv[1:]
strips = usage = "-"
if status == "tiled":
    doc = json.load(open(path))
    strips = str(len(doc["strips"]))
    usage = "%.4f" % doc["material_usage"]
print("\t".join([mesh, faces, status, "%.2f" % float(tile), "%.3f" % float(smsp),
                 "%.1f" % (float(tile) / float(smsp)), strips, usage, "%.0f" % (int(rss_kb) / 1024)]))
PY
    tail -1 "$out" >&2
    rm -f "$tmp/t.json"
  done
done
python3 - "$out" <<'PY' | tee -a "$out" >&2
import csv, math, statistics, sys
with open(sys.argv[1]) as table:
    tiled = [r for r in csv.DictReader((l for l in table if not l.startswith("#")), delimiter="\t")
             if r["status"] == "tiled"]
rows = {}
for r in tiled:
    rows.setdefault(r["mesh"], []).append((int(r["faces"]), float(r["tile_seconds"]), float(r["smsp_seconds"])))
def slope(pts):  # least squares on log-log axes
    return statistics.linear_regression([math.log(n) for n, _ in pts], [math.log(t) for _, t in pts]).slope
for mesh, pts in rows.items():
    if len(pts) < 2:
        continue
    print("# fit: %s: tile seconds ~ faces^%.2f, smsp seconds ~ faces^%.2f over %d..%d faces (%d rungs)"
          % (mesh, slope([(n, t) for n, t, _ in pts]), slope([(n, s) for n, _, s in pts]),
             min(p[0] for p in pts), max(p[0] for p in pts), len(pts)))
PY
echo "wrote $out" >&2
