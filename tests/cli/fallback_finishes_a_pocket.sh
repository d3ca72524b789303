#!/usr/bin/env bash
# The fallback candidates (docs/algorithm.md §4.3, issue 21): on the 1K terrain at δ 0.3 along
# x through the centroid of face ⌊0.37 F⌋ (the robustness ladder's second point), the thesis' search
# and its severed pieces find no next curve beyond a chain folded into a pocket (exit 1, class
# pocket). With --fallback, pieces through points inside R cut the pocket off and the tiling
# finishes; some of its curves come from the fallback (their origin names a point inside R),
# and `check` passes.
#   fallback_finishes_a_pocket.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen terrain --faces 1000 -o terrain.off > /dev/null || fail "gen"
args=(--width 0.3 --direction 1,0,0 --point 0.5277777777777778,-0.30158730158730157,-0.18866073658659102)
"$bin" tile terrain.off "${args[@]}" -o plain.json > /dev/null 2> plain.txt
code=$?
[ $code -eq 1 ] || fail "without --fallback: exit $code, not 1: $(tail -1 plain.txt)"
"$bin" tile terrain.off "${args[@]}" --fallback -o t.json > /dev/null 2> err.txt
code=$?
[ $code -eq 0 ] || fail "tile --fallback: exit $code: $(tail -1 err.txt)"
grep -q '"origin": "point [0-9]* inside R' t.json || fail "no curve from the fallback"
"$bin" check terrain.off t.json > check.txt 2>&1 || fail "check: $(grep FAIL check.txt)"
[ "$failures" -eq 0 ] && echo "ok the fallback finishes the terrain's pocket and check passes"
exit "$failures"
