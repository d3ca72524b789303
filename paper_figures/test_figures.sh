#!/usr/bin/env bash
# make_figures.sh --quick from the built tree: every figure and table file is written,
# non-empty, and each PNG has the pixel size its figure is drawn at (a picture that failed to
# draw, or a Chromium that did not render index.html, leaves a file missing or of another size).
#   test_figures.sh BUILD_DIR
set -u
build=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
"$(dirname "$0")/make_figures.sh" --quick --out "$out" "$build" || fail "make_figures.sh --quick exited $?"
/usr/bin/python3 - "$out" <<'PY' || fail "figure files"
import csv, os, sys
from PIL import Image
out = sys.argv[1]
expected = {"fig-1.1a.png": (1200, 900), "fig-1.1b.png": (1200, 900), "fig-2.1.png": (1800, 1200),
            "fig-2.2.png": (1600, 850), "fig-3.2.png": (900, 1050), "fig-5.1.png": (1800, 1250),
            "fig-5.2.png": (1600, 850), "fig-5.3.png": (1600, 850), "fig-5.7.png": (1400, 850),
            "index.png": (1400, 2400)}
bad = []
for name, size in expected.items():
    path = os.path.join(out, name)
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        bad.append("%s: missing or empty" % name)
        continue
    got = Image.open(path).size
    if got != size:
        bad.append("%s: %dx%d pixels, expected %dx%d" % ((name,) + got + size))
    # A blank picture (one colour) is a figure that drew nothing.
    if len(Image.open(path).convert("RGB").getcolors(1 << 20) or [0, 0]) < 2:
        bad.append("%s: a single colour" % name)
for name in ["fig-3.2.svg", "table-5.1.md", "table-5.1.csv", "index.html", "commands.txt"]:
    if not os.path.isfile(os.path.join(out, name)) or os.path.getsize(os.path.join(out, name)) == 0:
        bad.append("%s: missing or empty" % name)
rows = list(csv.DictReader(open(os.path.join(out, "table-5.1.csv"))))
if [r["mesh"] for r in rows] != ["Skull", "Hood", "Hat", "Taller hat", "Face", "Ship hull", "Plane fuselage",
                                 "Synthetic roof"]:
    bad.append("table-5.1.csv: rows %s" % [r["mesh"] for r in rows])
for r in rows:  # a row is produced (with check's verdict) or says why not
    if not ((r["faces"] and r["check"] in ("pass", "fail")) or r["note"].startswith("not produced")):
        bad.append("table-5.1.csv: row %s neither produced nor explained" % r["mesh"])
page = open(os.path.join(out, "index.html")).read()
for name in expected:
    if name != "index.png" and name not in page:
        bad.append("index.html does not show %s" % name)
for b in bad:
    print(b)
sys.exit(1 if bad else 0)
PY
[ $failures -eq 0 ] && echo "all figures written" || exit 1
