#!/usr/bin/env bash
# --jobs 1 (the sides one after the other) and --jobs 2 (the double kernel's sides in two
# threads sharing the mesh) write one tiling: the OBJ byte for byte, and the JSON byte for
# byte once its measurements (seconds, memory peaks), which no two runs share, are removed.
# A roof and a severed hat, so that both sides hold several strips.
#   jobs_give_one_tiling.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
measured_out() {  # tiling.json: the file without its measurements, on stdout
  python3 - "$1" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["stats"] = {k: v for k, v in doc["stats"].items() if not k.startswith(("seconds", "peak_"))}
print(json.dumps(doc, indent=1, sort_keys=True))
PY
}
for shape in roof hat; do
  "$bin" gen "$shape" --faces 400 -o "$shape.off" > /dev/null || fail "gen $shape"
  for jobs in 1 2; do
    "$bin" tile "$shape.off" --width 0.1 --jobs "$jobs" -o "$shape-$jobs.json" > /dev/null 2> err.txt ||
      fail "$shape, --jobs $jobs: $(cat err.txt)"
    measured_out "$shape-$jobs.json" > "$shape-$jobs.txt"
  done
  python3 -c "import json, sys; assert json.load(open(sys.argv[1]))['stats']['strips'] > 4" "$shape-1.json" ||
    fail "$shape: too few strips to test"
  cmp -s "$shape-1.txt" "$shape-2.txt" || fail "$shape: the JSON of --jobs 2 differs from --jobs 1's"
  cmp -s "$shape-1.obj" "$shape-2.obj" || fail "$shape: the OBJ of --jobs 2 differs from --jobs 1's"
done
[ "$failures" -eq 0 ] && echo "ok --jobs 1 and --jobs 2 write one tiling"
exit "$failures"
