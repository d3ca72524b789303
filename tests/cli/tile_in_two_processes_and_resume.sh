#!/usr/bin/env bash
# --jobs 2 (the two sides in two processes) and --checkpoint (each side's state after every
# strip, resumed from) write the tiling a plain run writes; a checkpoint of another computation
# or a malformed one is refused with exit 2, naming the file and line, and no output file.
#   tile_in_two_processes_and_resume.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen hat --faces 100 -o hat.off > /dev/null || fail "gen"
args=(hat.off --point 0.11,0.05,0.99 --direction 1,0.07,0)
"$bin" tile "${args[@]}" --width 0.2 -o one.json > /dev/null 2> err.txt || fail "one process: $(cat err.txt)"
"$bin" tile "${args[@]}" --width 0.2 --jobs 2 -o two.json > /dev/null 2> err.txt || fail "two processes: $(cat err.txt)"
"$bin" tile "${args[@]}" --width 0.2 --jobs 2 --checkpoint ck -o three.json > /dev/null 2> err.txt || fail "checkpointed: $(cat err.txt)"
[ -s ck/side+1.ckpt ] && [ -s ck/side-1.ckpt ] || fail "no checkpoint files in ck/"
# From the finished checkpoints: nothing is recomputed, the same tiling is written.
"$bin" tile "${args[@]}" --width 0.2 --checkpoint ck -o four.json > /dev/null 2> err.txt || fail "resumed: $(cat err.txt)"
grep -q "side 1 resumed from ck/side+1.ckpt: .* strips (finished)" err.txt || fail "resume message: $(cat err.txt)"
same() {  # the tilings without their timings
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    for k in ("seconds", "seconds_tiling_sides"):
        d["stats"].pop(k, None)
    d["mesh"].pop("file", None)
sys.exit(0 if a == b else 1)
PY
}
python3 -c "import json; d = json.load(open('one.json')); assert d['stats']['strips'] > 4" || fail "too few strips to test"
for f in two three four; do same one.json $f.json || fail "$f.json differs from one.json"; done
# Another width is another computation: its checkpoint is not resumed.
"$bin" tile "${args[@]}" --width 0.15 --checkpoint ck -o five.json > /dev/null 2> err.txt
status=$?
[ "$status" -eq 2 ] || fail "another width: exit $status, expected 2: $(cat err.txt)"
grep -q "checkpoint ck/side+1.ckpt, line 2: written by another computation" err.txt || fail "message: $(cat err.txt)"
[ ! -e five.json ] || fail "five.json written from a refused checkpoint"
# A checkpoint cut short is refused, naming its line.
head -c 3000 ck/side-1.ckpt > cut && mv cut ck/side-1.ckpt
"$bin" tile "${args[@]}" --width 0.2 --checkpoint ck -o six.json > /dev/null 2> err.txt
status=$?
[ "$status" -eq 2 ] || fail "cut short: exit $status, expected 2: $(cat err.txt)"
grep -Eq "checkpoint ck/side-1.ckpt, line [0-9]+: " err.txt || fail "message: $(cat err.txt)"
[ ! -e six.json ] || fail "six.json written from a refused checkpoint"
[ "$failures" -eq 0 ] && echo "ok two processes and resumed checkpoints write the one-process tiling"
exit "$failures"
