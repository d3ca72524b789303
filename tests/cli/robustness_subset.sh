# A few ~300-face cases of the robustness ladder (bench/robustness.sh) that tile
# today, double kernel: each must tile, and `check` must pass the tiling. The rest of the
# ladder measures what does not tile yet; these must not regress.
. "$(dirname "$0")/common.bash"
for case in "lshape 0.1 1,0,0" "lshape 0.2 0,1,0" "scan 0.1 1,0,0" "scan 0.2 0,1,0" "refined 0.1 0,1,0" \
            "refined 0.2 1,0,0"; do
  set -- $case
  shape=$1 width=$2 direction=$3
  "$bin" gen "$shape" --faces 300 -o "$shape.off" > /dev/null || fail "gen $shape"
  if "$bin" tile "$shape.off" --width "$width" --direction "$direction" -o t.json > out.txt 2> err.txt; then
    "$bin" check "$shape.off" t.json > check.txt 2>&1 || fail "$case: check fails the tiling: $(tail -3 check.txt)"
  else
    fail "$case: tile failed: $(tail -1 err.txt)"
  fi
  rm -f t.json t.obj t.svg
done
exit $((failures > 0))
