#!/usr/bin/env bash
# The sanity limits checked before the work starts (README, "Limits"), each refused with exit 2,
# one line naming the element or the numbers, and no output file; each lifted by its flag. And
# the mesh checksum: `check` refuses a tiling of another mesh, naming both checksums, and warns
# on a file without one.
source "$(dirname "$0")/common.bash"
data=$2

# expect STATUS WORDS... -- COMMAND...: the exit status, every word on stderr, no OUT.* file.
expect() {
  local status=$1 words=() rc
  shift
  while [[ $1 != -- ]]; do words+=("$1"); shift; done
  shift
  rm -f OUT.*
  "$@" > out.txt 2> err.txt
  rc=$?
  [[ $rc -eq $status ]] || fail "$*: exit $rc, expected $status: $(head -c 300 err.txt)"
  for w in "${words[@]}"; do grep -qF -- "$w" err.txt || fail "$*: stderr lacks '$w': $(head -c 300 err.txt)"; done
  if [[ $status -ne 0 ]]; then
    ls OUT.* > /dev/null 2>&1 && fail "$*: an output file was written"
    [[ $(wc -l < err.txt) -eq 1 ]] || fail "$*: $(wc -l < err.txt) lines on stderr, expected 1"
  fi
}

"$bin" gen hat --faces 50 -o hat50.off > /dev/null || fail "gen hat"
"$bin" gen grid --faces 50 -o grid50.off > /dev/null || fail "gen grid"

# Absurd geometry: the fuzzer's spike (vertex 7's x became -8e11), under both kernels and all
# three geometric commands; before, `walk` ended in exit 3.
spike="$data/../fuzz/regressions/mesh_reader/hat50_vertex7_x_minus_8e11.off"
for k in double exact; do
  expect 2 "vertex 7 (line 10) is out of scale" "8e+11 from the median vertex" "--allow-extreme-geometry" -- \
    "$bin" walk "$spike" --kernel $k -o OUT.json
done
expect 2 "vertex 7 (line 10) is out of scale" -- "$bin" tile "$spike" --width 0.3 -o OUT.json
expect 2 "vertex 7 (line 10) is out of scale" -- "$bin" bound "$spike" --width 0.3 -o OUT.json
# Lifted, the double kernel's walk now refuses at the spike itself, naming it (exit 1, not 3).
expect 1 "at vertex 7" "double precision" "--kernel exact" -- \
  "$bin" walk "$spike" --allow-extreme-geometry -o OUT.json

# A corner angle of 2e-12 rad: refused for the double kernel, resolved by the exact one.
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1e-12 0.5 0\n3 0 1 3\n3 0 3 2\n' > sliver.off
expect 2 "face 1 (line 8) has a corner angle of 2e-12 rad at vertex" "below 1e-10 rad" -- \
  "$bin" walk sliver.off --point 0.5,0.2,0 -o OUT.json
expect 0 -- "$bin" walk sliver.off --point 0.5,0.2,0 --kernel exact -o OUT.json
expect 0 -- "$bin" walk sliver.off --point 0.5,0.2,0 --allow-extreme-geometry -o OUT.json

# --max-strips: issue 27's 1e-6 width, refused with the estimate before any strip; 0 lifts it
# (checked here on a width that needs few strips, to keep the test short).
expect 2 "needs about 3333336 strips" "more than --max-strips 10000" "--max-strips 0" -- \
  "$bin" tile grid50.off --point 0.5,0.41,0 --width 0.0000003 -o OUT.json
expect 2 "more than --max-strips 3" -- "$bin" tile grid50.off --point 0.5,0.41,0 --width 0.3 --max-strips 3 -o OUT.json
expect 0 -- "$bin" tile grid50.off --point 0.5,0.41,0 --width 0.3 --max-strips 0 -o OUT.json
expect 2 "too small for a double" -- "$bin" tile grid50.off --width 1e-400 -o OUT.json

# --max-snap: a point 170 units from a 1-unit mesh; lifted by inf; the default point is exempt.
expect 2 "--point is 170 from the mesh" "more than --max-snap 0.25" "--max-snap inf" -- \
  "$bin" walk grid50.off --point 0.5,0.41,170 -o OUT.json
expect 0 -- "$bin" walk grid50.off --point 0.5,0.41,170 --max-snap inf -o OUT.json
expect 2 "more than --max-snap 0.01" -- "$bin" bound grid50.off --point 0.5,0.41,0.1 --max-snap 0.01 -o OUT.json
expect 0 -- "$bin" walk hat50.off -o OUT.json

# An unwritable output: exit 2 before the work starts, naming the path.
expect 2 "no/such/folder/t.json" -- "$bin" tile grid50.off --width 0.3 -o no/such/folder/t.json
mkdir -p ro && chmod a-w ro
if ! touch ro/probe 2> /dev/null; then  # (root writes anywhere: skipped then)
  expect 2 "ro/t.json" -- "$bin" walk grid50.off -o ro/t.json
fi
mkdir -p dir.json
expect 2 "dir.json" "is a directory" -- "$bin" walk grid50.off -o dir.json

# The checksum: in the file, checked by `check`; another mesh of the same size is refused by
# both checksums; a file without one is checked with a warning.
"$bin" tile grid50.off --point 0.5,0.41,0 --width 0.3 -o t.json > /dev/null || fail "tile grid50"
sum=$(python3 -c "import json; print(json.load(open('t.json'))['mesh']['checksum'])")
[[ $sum =~ ^fnv1a64:[0-9a-f]{16}$ ]] || fail "mesh.checksum is '$sum'"
"$bin" check grid50.off t.json > out.txt 2> err.txt || fail "check of its own mesh: $(cat err.txt)"
[[ -s err.txt ]] && fail "check of its own mesh warned: $(cat err.txt)"
sed '3s/^0 0 0$/0 0 0.001/' grid50.off > moved.off
cmp -s grid50.off moved.off && fail "moved.off is grid50.off"
other=$("$bin" check moved.off t.json 2>&1 > /dev/null)
[[ $? -ne 0 ]] || true
[[ $other == *"checksum $sum; this mesh has checksum fnv1a64:"* ]] || fail "check of another mesh: '$other'"
"$bin" check moved.off t.json > /dev/null 2>&1
[[ $? -eq 2 ]] || fail "check of another mesh: not exit 2"
python3 -c "
import json; d = json.load(open('t.json')); del d['mesh']['checksum']; json.dump(d, open('old.json', 'w'))"
"$bin" check grid50.off old.json > out.txt 2> err.txt || fail "check of a file without checksum: exit $?"
grep -q "warning: the tiling has no mesh.checksum" err.txt || fail "no warning for a file without checksum"
for f in walk bound; do
  "$bin" $f grid50.off --point 0.5,0.41,0 -o $f.json > /dev/null || fail "$f grid50"
  [[ $(python3 -c "import json; print(json.load(open('$f.json'))['mesh']['checksum'])") == "$sum" ]] ||
    fail "$f.json: mesh.checksum differs from the tiling's"
done

[[ $failures -eq 0 ]] && echo "all input-limit cases passed"
exit $((failures > 0))
