#!/usr/bin/env bash
# The Fig. 2.1 baseline (parameter_lines): on a plane (developable, LSCM an isometry up to the
# scale it normalises) its lines are straight and exactly δ apart, so check passes all five
# tests; on the hemisphere the parameterisation distorts and check's worst d/δ exceeds 1;
# bad input exits 2 with no file written.
#   test_parameter_lines.sh STRAIGHTSTRIP_BINARY PARAMETER_LINES_BINARY
lines=$(realpath "$2")
. "$(dirname "$0")/../tests/cli/common.bash"  # bin=$1, a scratch directory, fail()
"$bin" gen grid --faces 800 -o grid.off > /dev/null || exit 1
"$bin" gen hat --faces 800 -o hat.off > /dev/null || exit 1
for method in lscm arap; do
  "$lines" grid.off --method $method --width 0.1 -o grid.json --report grid.check.json > out.txt 2>&1 ||
    fail "grid $method: exit $? ($(cat out.txt))"
  /usr/bin/python3 - grid.check.json <<'PY' || fail "grid $method: check should pass every test"
import json, sys
r = json.load(open(sys.argv[1]))
failed = [k for k, c in r["checks"].items() if not c["passed"]]
assert not failed, [(k, r["checks"][k]["summary"]) for k in failed]
PY
  "$lines" hat.off --method $method --width 0.1 -o hat.json --report hat.check.json > out.txt 2>&1 ||
    fail "hat $method: exit $? ($(cat out.txt))"
  /usr/bin/python3 - hat.check.json hat.json <<'PY' || fail "hat $method: the width should break"
import json, sys
r, t = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
w = r["checks"]["width"]
assert not w["passed"] and w["figures"]["worst_ratio"] > 1.05, w["summary"]
assert r["checks"]["structure"]["passed"] and r["checks"]["crossings"]["passed"], "not a well-formed tiling"
assert r["checks"]["usage"]["passed"], r["checks"]["usage"]["summary"]  # strip areas sum to the mesh's
PY
done
"$lines" missing.off --method lscm -o x.json --report x.check.json > out.txt 2>&1
[ $? -eq 2 ] || fail "a missing mesh should exit 2"
[ -e x.json ] && fail "a missing mesh should write no file"
"$lines" grid.off --method abf -o x.json --report x.check.json > out.txt 2>&1
[ $? -eq 2 ] || fail "an unknown method should exit 2"
[ $failures -eq 0 ] && echo "parameter_lines: all passed" || exit 1
