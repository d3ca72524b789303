#!/usr/bin/env bash
# A spike (windows.h, known limits): vertex 82 of the 0.1 grid raised 0.2 is spherical with a
# total angle below π, which the window engine does not handle. Reached by the windows, it is
# a limit met by this input: exit 1 with one line naming the vertex, no output file; not exit 3
# ("internal error"), under either kernel.
#   unsupported_vertex_is_an_error.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
data=$2
for kernel in double exact; do
  "$bin" bound "$data/spiked_grid.off" --kernel "$kernel" --point 0.05,0.5,0 --direction 1,0,0 --width 0.35 \
    -o b.json > out.txt 2> err.txt
  status=$?
  [ "$status" -eq 1 ] || fail "$kernel: exit status $status, expected 1: $(cat err.txt)"
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "$kernel: expected one line on stderr: $(cat err.txt)"
  grep -q "spherical vertex 82 has total angle at most π" err.txt || fail "$kernel: message: $(cat err.txt)"
  [ ! -e b.json ] || fail "$kernel: a partial b.json was written"
  # Narrower, the windows stop short of the spike: the bound is traced.
  "$bin" bound "$data/spiked_grid.off" --kernel "$kernel" --point 0.05,0.5,0 --direction 1,0,0 --width 0.25 \
    -o ok.json > /dev/null 2> err.txt || fail "$kernel: width 0.25: $(cat err.txt)"
done
[ "$failures" -eq 0 ] && echo "ok the spike is refused with exit 1 under both kernels"
exit "$failures"
