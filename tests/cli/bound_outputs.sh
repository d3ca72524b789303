#!/usr/bin/env bash
# `straightstrip bound`: its JSON (source, upper_bound, convex_corners, stats), OBJ and SVG on a
# plane (U exactly the offset line) and a sphere cap (convex corners) under both kernels, the
# failure mode "R reaches the boundary everywhere", and bad arguments refused with exit 2 and
# no output file.
#   bound_outputs.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
"$bin" gen grid --faces 2000 -o grid.off > /dev/null || exit 1
"$bin" gen hat --faces 2000 -o hat.off > /dev/null || exit 1
for k in double exact; do
  if "$bin" bound grid.off --point 0.5,0.5,0 --direction 1,0,0 --width 0.125 --kernel $k -o grid-$k.json > out.txt 2>&1; then
    for f in grid-$k.json grid-$k.obj grid-$k.svg; do [ -s "$f" ] || fail "bound grid ($k): no $f"; done
    python3 - "grid-$k.json" <<'PY' || fail "bound grid ($k): JSON content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["status"] == "found", d["status"]
assert d["source"]["segments"][0], "no source"
ys = {round(p["xyz"][1], 12) for p in d["upper_bound"]}
assert ys == {0.625}, ys                       # the offset line y = 0.5 + 0.125
xs = [p["xyz"][0] for p in d["upper_bound"]]
assert abs(xs[0]) < 1e-12 and abs(xs[-1] - 1) < 1e-12, (xs[0], xs[-1])
assert d["convex_corners"] == []
for key in ("windows", "splits", "pseudo_sources", "faces_visited", "peak_windows"):
    assert key in d["stats"], key
PY
  else
    cat out.txt; fail "bound grid ($k)"
  fi
  if "$bin" bound hat.off --point 0.3,0.2,0.9 --direction 1,-0.5,0 --width 0.15 --side -1 --kernel $k -o hat-$k.json > out.txt 2>&1; then
    python3 - "hat-$k.json" <<'PY' || fail "bound hat ($k): JSON content"
import json, sys, math
d = json.load(open(sys.argv[1]))
assert d["status"] == "found"
assert len(d["convex_corners"]) > 0
for c in d["convex_corners"]:
    a, b = c["cone"]
    assert abs(math.sqrt(sum(x * x for x in a)) - 1) < 1e-9 and abs(math.sqrt(sum(x * x for x in b)) - 1) < 1e-9
    assert c["cone_angle"] > 0
PY
  else
    cat out.txt; fail "bound hat ($k)"
  fi
done
# R reaches the boundary everywhere: reported, not an error.
"$bin" bound grid.off --point 0.5,0.5,0 --direction 1,0,0 --width 0.6 -o wide.json > out.txt 2>&1 || fail "bound wide"
grep -q "reaches the mesh boundary everywhere" out.txt || fail "bound wide: message"
# Bad arguments: exit 2, a message naming the option, no output.
for args in "--width -0.1" "--width abc" "--side 0" "--point 1,2"; do
  "$bin" bound grid.off $args -o bad.json > out.txt 2> err.txt
  code=$?
  [ $code -eq 2 ] || fail "bound $args: exit $code, expected 2"
  [ -e bad.json ] && fail "bound $args: wrote bad.json"
  grep -q -- "${args%% *}" err.txt || fail "bound $args: message does not name ${args%% *}: $(cat err.txt)"
done
[ $failures -eq 0 ] && echo "all bound checks passed"
exit $failures
