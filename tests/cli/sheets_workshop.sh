#!/usr/bin/env bash
# `straightstrip sheets` and `tile --sheets` on the 2K hull at δ 0.1 and the severed 2K hat
# (README "Workshop"): the files are written; Debian's ezdxf reads every DXF back with layers
# CUT/ETCH/LABEL, one closed rectangle per piece of the cut list's length and δ high, trim
# lines inside their pieces, every mark name twice; widths within δ; labels unique; the cut
# list sums to area(M); the hat gives a part per segment. Bad input: exit 2 (1 for too few
# planks), a message naming the problem, and no folder.
#   sheets_workshop.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
py=/usr/bin/python3  # Debian's, with python3-ezdxf (.ci/install-deps)
"$py" -c "import ezdxf" || { echo "FAIL python3-ezdxf is not installed (.ci/install-deps)"; exit 1; }

"$bin" gen hull --faces 2000 -o hull.off > /dev/null || exit 1
"$bin" tile hull.off --width 0.1 -o hull.json --sheets hull-pieces > tile.txt 2>&1 || { cat tile.txt; fail "tile --sheets"; }
ls hull-pieces/piece_A1.svg hull-pieces/piece_A1.dxf hull-pieces/cutlist.csv > /dev/null || fail "tile --sheets: files missing"
"$bin" sheets hull.off hull.json -o hull-out --sheet 4.3x1.25 --stock 4.5 --kerf 0.004 > sheets.txt 2>&1 ||
  { cat sheets.txt; fail "sheets hull"; }
for f in cutlist.csv marks.csv nesting.csv nesting.svg strips.obj strips.mtl cut_mesh.ply sheet_01.svg sheet_01.dxf; do
  [ -s "hull-out/$f" ] || fail "sheets hull: no $f"
done

# What the cut list, the tiling and the DXFs say must agree (one Python for all the checks).
verify() {  # folder tiling.json
  "$py" - "$1" "$2" <<'PY'
import csv, glob, json, math, sys, collections
import ezdxf
folder, tiling = sys.argv[1], json.load(open(sys.argv[2]))
delta = tiling["parameters"]["width"]
bad = []
lines = open(folder + "/cutlist.csv").read().split("\n\n")
rows = list(csv.DictReader(lines[0].splitlines()))
summary = dict(r for r in csv.reader(lines[1].splitlines()[1:]) if r)
labels = [r["label"] for r in rows]
if len(set(labels)) != len(labels): bad.append("labels not unique")
if len(rows) != len(tiling["strips"]): bad.append("%d rows for %d strips" % (len(rows), len(tiling["strips"])))
for r in rows:
    if r["max_width_m"] and float(r["max_width_m"]) > delta * (1 + 1e-9): bad.append(r["label"] + " wider than delta")
area = sum(float(r["area_m2"]) for r in rows)
if abs(area - tiling["mesh"]["area"]) > 1e-6 * tiling["mesh"]["area"]: bad.append("areas sum to %r, area(M) %r" % (area, tiling["mesh"]["area"]))
if abs(float(summary["total_area_m2"]) - area) > 1e-9 * area: bad.append("summary area")
segments = {c["id"]: len(c["segments"]) for c in tiling["curves"]}
parts = sum(int(r["parts"]) for r in rows)
if parts != sum(segments[s["inner"]] for s in tiling["strips"]): bad.append("parts are not one per segment")
rects, trims, marks, piece_labels = [], [], collections.Counter(), []
for f in sorted(glob.glob(folder + "/*.dxf")):
    doc = ezdxf.readfile(f)
    layers = {l.dxf.name for l in doc.layers}
    if not {"CUT", "ETCH", "LABEL"} <= layers: bad.append(f + ": layers " + str(layers))
    msp = doc.modelspace()
    for e in msp.query("POLYLINE"):
        pts = [(v.dxf.location[0], v.dxf.location[1]) for v in e.vertices]
        box = (min(p[0] for p in pts), min(p[1] for p in pts), max(p[0] for p in pts), max(p[1] for p in pts))
        if e.dxf.layer == "CUT": (rects if e.is_closed else trims).append((f, box))
    for e in msp.query("TEXT"):
        if e.dxf.layer == "ETCH": marks[e.dxf.text] += 1
        if e.dxf.layer == "LABEL" and not e.dxf.text.startswith(("in:", "out:")): piece_labels.append(e.dxf.text)
if len(rects) != parts: bad.append("%d closed CUT polylines for %d pieces" % (len(rects), parts))
for f, (x0, y0, x1, y1) in rects:
    if abs((y1 - y0) - delta) > 1e-9: bad.append("a piece %r high" % (y1 - y0))
if len(rows) == parts:  # one part per strip: the rectangles are the material lengths
    want = sorted(float(r["material_length_m"]) for r in rows)
    got = sorted(x1 - x0 for f, (x0, y0, x1, y1) in rects)
    if any(abs(a - b) > 1e-8 for a, b in zip(want, got)): bad.append("rectangle lengths differ from the cut list")
for f, t in trims:  # each trim line lies in one rectangle of its sheet
    if not any(g == f and t[0] >= r[0] - 1e-9 and t[2] <= r[2] + 1e-9 and t[1] >= r[1] - 1e-9 and t[3] <= r[3] + 1e-9
               for g, r in rects):
        bad.append(f + ": a trim line outside every piece")
if sorted(piece_labels) != sorted(set(piece_labels)) or len(piece_labels) != parts: bad.append("piece labels")
unpaired = [m for m, n in marks.items() if n != 2]
if unpaired: bad.append("marks without exactly one partner: " + ", ".join(unpaired[:5]))
with open(folder + "/marks.csv") as m:
    if sum(1 for _ in m) - 1 != 2 * len(marks): bad.append("marks.csv and the DXFs disagree")
print("\n".join(bad) if bad else "ok %d pieces, %d mark pairs" % (parts, len(marks)))
sys.exit(1 if bad else 0)
PY
}
verify hull-out hull.json || fail "hull: the outputs disagree"
verify hull-pieces hull.json || fail "hull, tile --sheets: the outputs disagree"
grep -q "^optimal,proved" hull-out/nesting.csv || fail "hull nesting not proved optimal: $(tail -5 hull-out/nesting.csv)"

# The severed hat at the bench's width (bench/tile_table.sh): a part per segment, area(M).
"$bin" gen hat --faces 2000 -o hat.off > /dev/null || exit 1
"$bin" tile hat.off --width 0.1 -o hat.json > tile.txt 2>&1 || { cat tile.txt; fail "tile hat"; }
"$bin" sheets hat.off hat.json -o hat-out --sheet 3.2x1.2 > sheets.txt 2>&1 || { cat sheets.txt; fail "sheets hat"; }
"$py" -c "import json,sys; sys.exit(0 if any(len(c['segments'])>1 for c in json.load(open('hat.json'))['curves']) else 1)" ||
  fail "the 2K hat is not severed"
verify hat-out hat.json || fail "hat: the outputs disagree"

# Bad input: exit status, message, no folder.
refused() {  # status pattern folder args...
  local status=$1 pattern=$2 folder=$3; shift 3
  "$bin" sheets "$@" -o "$folder" > out.txt 2>&1
  local rc=$?
  [ $rc -eq "$status" ] || fail "sheets $*: exit $rc, expected $status: $(cat out.txt)"
  grep -q "$pattern" out.txt || fail "sheets $*: no '$pattern' in: $(cat out.txt)"
  [ ! -e "$folder" ] || fail "sheets $*: left $folder"
  ! ls -a | grep -q "\.tmp-" || fail "sheets $*: left a temporary folder"
}
refused 2 "mesh" bad1 hat.off hull.json
"$bin" gen hull --faces 2000 --beam 1.2 -o wide.off > /dev/null || exit 1
refused 2 "another mesh" bad2 wide.off hull.json
refused 2 "smaller than piece [AB][0-9]" bad3 hull.off hull.json --sheet 1x1
longest=$("$py" -c "
import csv; rows=list(csv.DictReader(open('hull-out/cutlist.csv').read().split('\n\n')[0].splitlines()))
print(max(rows, key=lambda r: float(r['material_length_m']))['label'])")
refused 2 "shorter than piece $longest " bad4 hull.off hull.json --stock 2
refused 1 "planks" bad5 hull.off hull.json --stock 5,2
refused 2 "expected mm, m or in\|units" bad6 hull.off hull.json --units ft
refused 2 "cannot write" /nonexistent/bad7 hull.off hull.json
exit $failures
