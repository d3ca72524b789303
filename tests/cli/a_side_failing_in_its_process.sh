#!/usr/bin/env bash
# A side that fails in its own process (--jobs 2) fails the run as it does in one process:
# the roof at undulation 0.15 has no valid neighbour on either side without severing (thesis
# 3.5). One process stops at side 1 and says so in one line; two processes stop at the first
# side to fail (the other is stopped, or fails alike), exit 1 with its message; neither run
# writes an output file.
#   a_side_failing_in_its_process.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen roof --faces 1000 --undulation 0.15 -o roof.off > /dev/null || fail "gen"
message="^straightstrip: error: no valid candidate neighbour beyond curve [0-9]* out from S on side -\?1 .*: severing \
(thesis 3.5) would be needed and is off$"
for jobs in 1 2; do
  "$bin" tile roof.off --no-severing --jobs "$jobs" -o t$jobs.json > /dev/null 2> all$jobs.txt
  status=$?
  # Progress lines ("strip k of about n, s elapsed") appear once a run passes a second, as on
  # a loaded machine; they are not the failure's message.
  grep -v "strip [0-9]* of about [0-9]*, .* elapsed$" all$jobs.txt > err$jobs.txt
  [ "$status" -eq 1 ] || fail "--jobs $jobs: exit $status, expected 1: $(cat err$jobs.txt)"
  lines=$(wc -l < err$jobs.txt)
  [ "$lines" -ge 1 ] && [ "$lines" -le "$jobs" ] || fail "--jobs $jobs: $lines lines on stderr: $(cat err$jobs.txt)"
  [ "$(grep -c "$message" err$jobs.txt)" -eq "$lines" ] || fail "--jobs $jobs: message: $(cat err$jobs.txt)"
  [ ! -e t$jobs.json ] && [ ! -e t$jobs.obj ] && [ ! -e t$jobs.svg ] || fail "--jobs $jobs: an output file was written"
done
grep -q "on side 1 " err1.txt || fail "one process: not side 1's message: $(cat err1.txt)"
[ "$failures" -eq 0 ] && echo "ok a side failing in its process fails the run with its own message"
exit "$failures"
