#!/usr/bin/env bash
# A straightest walk from the pole of a symmetric hat along a meridian meets a vertex at every
# step and leaves the pole exactly along an edge. Proving those zeros exactly would take CORE
# far too long; the exact kernel must refuse at once (exit 1, one line saying why and what to
# do) and write nothing, while the double kernel decides within its tolerance.
#   exact_refuses_rather_than_hangs.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
"$bin" gen hat --faces 800 -o hat.off > /dev/null || exit 1
timeout 60 "$bin" walk hat.off --kernel exact --point 0,0,1 --direction 1,0,0 -o w.json > out.txt 2> err.txt
status=$?
fail=0
[ "$status" -eq 1 ] || { echo "FAIL exit status $status, expected 1"; fail=1; }
[ "$(wc -l < err.txt)" -eq 1 ] || { echo "FAIL expected one line on stderr:"; cat err.txt; fail=1; }
grep -q "cannot decide whether a value is exactly zero" err.txt || { echo "FAIL message:"; cat err.txt; fail=1; }
grep -q -- "--kernel double" err.txt || { echo "FAIL message does not say what to do"; fail=1; }
[ ! -e w.json ] || { echo "FAIL a partial w.json was written"; fail=1; }
"$bin" walk hat.off --kernel double --point 0,0,1 --direction 1,0,0 -o d.json > /dev/null || { echo "FAIL double walk"; fail=1; }
"$bin" check hat.off d.json > /dev/null || { echo "FAIL check of the double walk"; fail=1; }
[ "$fail" -eq 0 ] && echo "ok exact kernel refuses in ${SECONDS}s; double kernel walks and checks"
exit $fail
