#!/usr/bin/env bash
# --jobs 2 (the two sides in two processes) and --checkpoint (each side's state after every
# strip, resumed from) write the tiling a plain run writes, under both kernels, and the exact
# kernel's sign counters count every side's work; a checkpoint of another computation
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
same() {  # the tilings without their timings and sign counters (tested below)
  python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    for k in ("seconds", "seconds_tiling_sides", "exact_refined_signs", "exact_field_zeros", "exact_core_signs"):
        d["stats"].pop(k, None)
    for k in [k for k in d["stats"] if k.startswith("peak_")]:  # memory peaks: measurements
        d["stats"].pop(k)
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
# The exact kernel's sign counters count the sides' work wherever it was done: in this process,
# in the two side processes, or in the run a checkpoint was written by. (They once counted the
# joining process only, the source geodesic's signs.) A side process starts without what the
# other side refined, so it counts at least as many.
"$bin" gen hat --faces 50 -o hat50.off > /dev/null || fail "gen 50"
exact=(hat50.off --kernel exact --width 0.3 --point 0.11,0.05,0.99 --direction 1,0.07,0)
"$bin" tile "${exact[@]}" --checkpoint ckx -o x1.json > /dev/null 2> err.txt || fail "exact, one process: $(cat err.txt)"
"$bin" tile "${exact[@]}" --jobs 2 -o x2.json > /dev/null 2> err.txt || fail "exact, two processes: $(cat err.txt)"
"$bin" tile "${exact[@]}" --checkpoint ckx -o x3.json > /dev/null 2> err.txt || fail "exact, resumed: $(cat err.txt)"
python3 - <<'PY' || fail "exact sign counters across processes and checkpoints"
import json
one, two, resumed = (json.load(open(f))["stats"] for f in ("x1.json", "x2.json", "x3.json"))
keys = ("exact_refined_signs", "exact_field_zeros", "exact_core_signs")
print("one process", [one[k] for k in keys], "two", [two[k] for k in keys], "resumed", [resumed[k] for k in keys])
assert one["exact_refined_signs"] > 0
assert all(two[k] >= one[k] for k in keys)
# Resumed from finished checkpoints the join and the output meet the sides' numbers afresh
# (read from the files, their enclosures not yet narrowed), so they may count more.
assert all(resumed[k] >= one[k] for k in keys)
PY
# Under the exact kernel too (a sampled direction's scale once came from enclosure midpoints,
# which depend on what was asked of a number before: side −1's doubles then differed in their
# last bits when it ran in its own process).
for f in x2 x3; do same x1.json $f.json || fail "$f.json differs from x1.json"; done
[ "$failures" -eq 0 ] && echo "ok two processes and resumed checkpoints write the one-process tiling"
exit "$failures"
