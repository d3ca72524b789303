#!/usr/bin/env bash
# Memory runs out (here an address-space limit of 80 MB on the 2K hat; in earnest the 40K
# fuselage's butterflies): exit 1 with one line saying so and no output file, not exit 3
# ("internal error: std::bad_alloc"), and never a butterfly dropped unsaid. 80 MB is far from
# both edges: the run needs 150-250 MB, at its peak after its last strip (150 MB was met or
# not from one run to the next), and it starts and reports in 30 MB.
#   out_of_memory_is_an_error.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
"$bin" gen hat --faces 2000 -o h.off > /dev/null || fail "gen hat"
(ulimit -v 80000; "$bin" tile h.off -o t.json > out.txt 2> err.txt)
status=$?
grep -v "strip .* of about" err.txt > lines.txt
[ "$status" -eq 1 ] || fail "exit status $status, expected 1: $(cat lines.txt)"
[ "$(wc -l < lines.txt)" -eq 1 ] || fail "expected one line besides progress on stderr: $(cat lines.txt)"
grep -q "^straightstrip: error: out of memory; no file written" lines.txt || fail "message: $(cat lines.txt)"
for f in t.json t.obj t.svg; do [ ! -e "$f" ] || fail "a partial $f was written"; done
# With room, the same command tiles.
"$bin" tile h.off -o t.json > /dev/null 2> err.txt || fail "without the limit: $(cat err.txt)"
[ "$failures" -eq 0 ] && echo "ok running out of memory is exit 1, one line, no file"
exit "$failures"
