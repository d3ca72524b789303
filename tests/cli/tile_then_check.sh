#!/usr/bin/env bash
# `straightstrip tile` then `straightstrip check`: every tiling produced must pass the
# independent checker (plane and jittered grid under both kernels, cylinder, ship hull,
# fuselage, roof, and the hemisphere, which needs severing, also from its pole vertex); a
# run over a second prints a progress line; quasi-geodesics bending at more vertices never
# shrink the first strip; with severing off, the hemisphere (whose discrete great arcs
# through S's poles miss them by about an edge, so no neighbour spans it) must fail with
# exit 1, a message naming the side and the curve, and no tiling file.
#   tile_then_check.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
tile_check() {  # name mesh kernel args...
  local name=$1 mesh=$2 kernel=$3; shift 3
  if "$bin" tile "$mesh" --kernel "$kernel" "$@" -o "$name-$kernel.json" > out.txt 2>&1; then
    for f in "$name-$kernel.json" "$name-$kernel.obj" "$name-$kernel.svg"; do [ -s "$f" ] || fail "tile $name ($kernel): no $f"; done
    "$bin" check "$mesh" "$name-$kernel.json" > check.txt 2>&1 || { cat check.txt; fail "check $name ($kernel)"; }
  else
    cat out.txt; fail "tile $name ($kernel)"
  fi
}
"$bin" gen grid --faces 800 -o grid.off > /dev/null || exit 1
"$bin" gen cylinder --faces 2000 -o cylinder.off > /dev/null || exit 1
"$bin" gen hull --faces 2000 -o hull.off > /dev/null || exit 1
"$bin" gen roof --faces 2000 -o roof.off > /dev/null || exit 1
"$bin" gen fuselage --faces 1000 -o fuselage.off > /dev/null || exit 1
"$bin" gen hat --faces 1000 -o hat.off > /dev/null || exit 1
"$bin" gen jittered_grid --faces 200 -o jittered.off > /dev/null || exit 1
tile_check grid grid.off double --point 0.5,0.41,0 --width 0.1
tile_check grid grid.off exact --point 0.5,0.41,0 --width 0.1
tile_check cylinder cylinder.off double --point 0.8775825619,0.4794255386,0.5 --direction 0,0,1 --width 0.1
tile_check jittered jittered.off double --width 0.1
tile_check jittered jittered.off exact --width 0.1
tile_check fuselage fuselage.off double --width 0.1
tile_check roof roof.off double --point 2.1,3.05,0 --direction 1,0.1,0 --width 0.3
tile_check hull hull.off double --width 0.1
# The 2K hull takes seconds: its log has the progress line (strip k of about n, elapsed).
grep -Eq "strip [0-9]+ of about [0-9]+, [0-9]+ s elapsed" out.txt || fail "tile hull: no progress line: $(head -3 out.txt)"
# Quasi-geodesics bending at more vertices: a superset of the butterfly's candidates, so the
# first strip's area cannot shrink (the greedy choices after it may differ).
"$bin" gen roof --faces 1000 --undulation 0.1 -o roof1k.off > /dev/null || exit 1
tile_check roof-bends0 roof1k.off double --width 0.1 --max-bends 0
tile_check roof-bends2 roof1k.off double --width 0.1 --max-bends 2
python3 -c 'import json,sys; a=[json.load(open(f))["strips"][0]["area"] for f in sys.argv[1:]]; sys.exit(0 if a[1] >= a[0] * (1 - 1e-12) else 1)' \
  roof-bends0-double.json roof-bends2-double.json || fail "tile roof: more bends gave a smaller first strip"
# The hemisphere tiles with severing: its curves are severed on one another near the poles.
tile_check hat hat.off double --width 0.1
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["parameters"]["severing"] and d["stats"]["severed_curves"] > 0 and any(len(c["segments"]) > 1 for c in d["curves"]) else 1)' hat-double.json ||
  fail "tile hat: no severed curve recorded"
# From the hemisphere's pole vertex along x, S runs along edges through a vertex on every ring,
# so neighbours cross S where it runs along an edge or at one of its vertices, never inside a
# face: severing cuts them there (a joint at a mesh vertex or on an edge).
"$bin" gen hat --faces 200 -o hat200.off > /dev/null || exit 1
tile_check hat-pole hat200.off double --width 0.1 --point 0,0,1 --direction 1,0,0
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if any("bary" not in s[-1] for c in d["curves"] for s in c["segments"][:-1]) else 1)' hat-pole-double.json ||
  fail "tile hat from its pole: no severed curve joined at a vertex or an edge of its parent"
# The taller hat (a half ellipsoid twice as tall): severed chains wrap round it until U closes
# on itself round a pocket. Whatever tile does there, it never writes a tiling that check
# rejects: it passes, or it fails with exit 1 and writes nothing.
"$bin" gen taller_hat --faces 1000 -o taller.off > /dev/null || exit 1
if "$bin" tile taller.off --width 0.1 -o taller.json > out.txt 2> err.txt; then
  "$bin" check taller.off taller.json > check.txt 2>&1 || { cat check.txt; fail "check taller hat"; }
else
  code=$?
  [ $code -eq 1 ] || fail "tile taller hat: exit $code, expected 0 or 1"
  [ -e taller.json ] && fail "tile taller hat: failed but wrote taller.json"
fi
# No valid candidate without severing: exit 1, the side and curve named, no file.
"$bin" tile hat.off --width 0.1 --no-severing -o hat.json > out.txt 2> err.txt
code=$?
[ $code -eq 1 ] || fail "tile hat: exit $code, expected 1"
grep -Eq "no valid candidate neighbour beyond (S|curve [0-9]+ out from S) on side -?1 .*severing \(thesis 3.5\) would be needed and is off" err.txt ||
  fail "tile hat: message: $(cat err.txt)"
[ -e hat.json ] && fail "tile hat: wrote hat.json"

[ $failures -eq 0 ] && echo "all tile checks passed"
exit $failures
