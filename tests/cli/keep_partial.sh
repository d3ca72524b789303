#!/usr/bin/env bash
# tile --keep-partial (docs/format.md §2, partial tilings): the roof at undulation 0.15 has no
# valid neighbour on side 1 without severing (thesis 3.5). With the flag the run still fails
# (exit 1, the same message) and writes no tiling, but the partial file holds the curves and
# strips made so far, "complete": false, the failure class and the failing curve's U; `check`
# accepts it and says it is partial. The same file claiming to be complete fails the check
# (its strips do not cover the mesh, and its last curve has no outer neighbour). Without the
# flag nothing is written. Under the exact kernel with --jobs 2 (its sides in processes, which
# hand back only finished sides) the flag is refused (exit 2).
#   keep_partial.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen roof --faces 1000 --undulation 0.15 -o roof.off > /dev/null || fail "gen"
"$bin" tile roof.off --no-severing -o t.json --keep-partial p.json > /dev/null 2> err.txt
code=$?
[ $code -eq 1 ] || fail "--keep-partial: exit $code, expected 1: $(cat err.txt)"
grep -q "^straightstrip: error: no valid candidate neighbour beyond curve [0-9]* out from S on side 1 " err.txt ||
  fail "--keep-partial: message: $(cat err.txt)"
[ ! -e t.json ] && [ ! -e t.obj ] || fail "--keep-partial: the tiling itself was written"
[ -e p.json ] || fail "--keep-partial: no partial file"
grep -q '"complete": false' p.json || fail "partial file: no \"complete\": false"
grep -q '"material_usage": null' p.json || fail "partial file: material_usage is not null"
grep -q '"class": "no_valid_candidate"' p.json || fail "partial file: failure class"
grep -q '"upper_bound": \[$' p.json || fail "partial file: the failing curve's U is empty or missing"
"$bin" check roof.off p.json > check.txt 2>&1
code=$?
[ $code -eq 0 ] || fail "check of the partial file: exit $code: $(cat check.txt)"
grep -q '^partial: the file is a partial tiling' check.txt || fail "check does not say the file is partial"
sed -e 's/"complete": false/"complete": true/' -e 's/"material_usage": null/"material_usage": 1.0/' p.json > c.json
"$bin" check roof.off c.json > check_c.txt 2>&1
code=$?
[ $code -eq 1 ] || fail "check of the partial file claiming completeness: exit $code, expected 1"
grep -q "^structure: FAIL" check_c.txt || fail "claimed complete: structure passes: $(cat check_c.txt)"
# Without the flag: nothing written, as before.
"$bin" tile roof.off --no-severing -o u.json > /dev/null 2>&1
[ ! -e u.json ] && [ "$(ls | grep -c '\.json$')" -eq 2 ] || fail "without --keep-partial a file was written"
"$bin" tile roof.off --no-severing --kernel exact --jobs 2 -o v.json --keep-partial q.json > /dev/null 2> err2.txt
code=$?
[ $code -eq 2 ] && [ ! -e q.json ] || fail "--keep-partial --kernel exact --jobs 2: exit $code, expected 2: $(cat err2.txt)"
[ "$failures" -eq 0 ] && echo "ok --keep-partial writes a partial tiling that check accepts"
exit "$failures"
