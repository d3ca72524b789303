#!/usr/bin/env bash
# A severed piece whose two ends on the curve come against the curve's order (issue 21): on the
# 800-face paraboloid bowl at δ 0.3 along y, curve 7's severed search met such a piece (cut at
# both arms of a chain folded into a pocket), and cutting the curve off between its ends threw
# "cannot create std::vector larger than max_size()" (exit 3, an internal error). The piece is
# refused now (docs/algorithm.md §11.4); the run ends as the method decides (0, or 1 with its
# reasons), never as an internal error. When it tiles, `check` passes.
#   severed_pieces_in_source_order.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen paraboloid --faces 800 -o bowl.off > /dev/null || fail "gen"
"$bin" tile bowl.off --width 0.3 --direction 0,1,0 -o t.json > /dev/null 2> err.txt
code=$?
case $code in
  0) "$bin" check bowl.off t.json > check.txt 2>&1 || fail "check: $(cat check.txt)" ;;
  1) grep -q "^straightstrip: error: no valid candidate neighbour" err.txt || fail "exit 1 with: $(cat err.txt)" ;;
  *) fail "exit $code: $(cat err.txt)" ;;
esac
grep -q "internal error" err.txt && fail "internal error: $(cat err.txt)"
[ "$failures" -eq 0 ] && echo "ok severed pieces against the curve's order are refused, not a crash"
exit "$failures"
