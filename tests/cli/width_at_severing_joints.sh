#!/usr/bin/env bash
# The width bound at the joints of severed curves (docs/algorithm.md §11.11 and §14), on the
# 50-face hat at δ 0.3 from its default source: the tiling `tile` writes passes `check`, and the
# tiling written before the joint rule (tests/data/hat50_w03_before_joint_rule.json), whose
# curve 6 passes 1.11 δ from the joint of the severed curve 5, fails it at that joint, with
# the distance.
#   width_at_severing_joints.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
data=$2
"$bin" gen hat --faces 50 -o hat50.off > /dev/null || exit 1
if "$bin" tile hat50.off --width 0.3 -o t.json > out.txt 2>&1 && "$bin" check hat50.off t.json > check.txt 2>&1; then
  grep -q "joints of severed curves, each a sample held to δ" check.txt ||
    fail "the check of a severed tiling does not report its joints: $(grep '^width' check.txt)"
else
  fail "the tiling of the 50-face hat at δ 0.3 is not written or fails check"; cat out.txt check.txt 2>/dev/null
fi
cp "$data/hat50_w03_before_joint_rule.json" old.json
status=0
"$bin" check hat50.off old.json > old.txt 2>&1 || status=$?
[ "$status" -eq 1 ] || fail "check of the tiling before the joint rule exits $status, not 1"
# The joint ends segments[0] of curve 5 (at s = 1.60846) and starts its segments[1] (s = 0).
grep -q "curve 5 outward (side +1): d/δ up to 1.110.* to curve 6) .* of segments\[1\]; worst at s = 0," old.txt ||
  fail "check does not name curve 5's joint, 1.110 δ from curve 6: $(grep '^width' old.txt)"
grep -q "^width: FAIL" old.txt || fail "the width check passes the tiling before the joint rule"
echo "$failures failures"
[ "$failures" -eq 0 ]
