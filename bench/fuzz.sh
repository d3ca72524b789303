#!/usr/bin/env bash
# Fuzzes each target of tests/fuzz/ for a stated time and writes one results line per target:
# inputs run, findings (crashes, sanitizer reports, internal errors), hangs (an input over
# 10 s), and the machine. With clang, the targets are libFuzzer fuzzers built with ASan + UBSan
# in build-fuzz/; without it (or with FUZZ_MODE=mutate), the replay driver's own mutations, in
# the ASan + UBSan build of CI's sanitizer job (build-sanitize/, .ci/sanitize), or in the
# build folder FUZZ_BUILD names, as it is (tests/fuzz/README.md). The seed corpus is never
# modified: libFuzzer's working corpus lives in the build folder, findings go to
# bench/results/fuzz-findings/TARGET/.
#
# usage: [FUZZ_MODE=mutate] [FUZZ_BUILD=DIR] bench/fuzz.sh [SECONDS_PER_TARGET (300)] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(mesh_reader tiling_reader checkpoint_reader decimal)

if [[ ${FUZZ_MODE:-} != mutate ]] && command -v clang++ > /dev/null; then
  mode=libfuzzer
  dir=build-fuzz
  CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRAIGHTSTRIP_LIBFUZZER=ON \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
elif [[ -n ${FUZZ_BUILD:-} ]]; then
  mode=mutate
  dir=$FUZZ_BUILD
else
  mode=mutate
  dir=build-sanitize
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DSTRAIGHTSTRIP_SANITIZE=ON -DCMAKE_CXX_COMPILER_LAUNCHER=ccache > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
fi
cmake --build "$dir" -j2 --target "${targets[@]/#/fuzz_}"
sanitizers=$(grep -q 'STRAIGHTSTRIP_SANITIZE:BOOL=ON' "$dir/CMakeCache.txt" && echo "address, undefined" || echo none)

bin="$dir/straightstrip"  # for bench_header's build line
source bench/lib.sh
mkdir -p bench/results
out="bench/results/fuzz-$(date -u +%Y%m%dT%H%M%S).tsv"
bench_header target mode seconds inputs findings hangs > "$out"
echo "# mode: $mode; build: $dir; sanitizers: $sanitizers; hang: an input running over 10 s" >> "$out"
status=0
for t in "${targets[@]}"; do
  seeds="tests/fuzz/corpus/$t"
  regressions="tests/fuzz/regressions/$t"
  findings="bench/results/fuzz-findings/$t"
  work="$dir/fuzz-corpus/$t"
  mkdir -p "$findings" "$work"
  log="$dir/fuzz-$t.log"
  dirs=("$seeds")
  [[ -d $regressions ]] && dirs+=("$regressions")
  set +e
  if [[ $mode == libfuzzer ]]; then
    (cd "$dir" && "./tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
       -print_final_stats=1 -artifact_prefix="$OLDPWD/$findings/" "$OLDPWD/$work" "${dirs[@]/#/$OLDPWD/}") \
       > "$log" 2>&1
    rc=$?
    inputs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
    hangs=$(grep -c 'ALARM: working on the last Unit for' "$log")
  else
    (cd "$findings" && timeout -s KILL $((seconds + 60)) "$OLDPWD/$dir/tests/fuzz/fuzz_$t" --mutate "$seconds" \
       "${dirs[@]/#/$OLDPWD/}") > "$log" 2>&1
    rc=$?
    inputs=$(grep -o '^runs [0-9]*' "$log" | awk '{print $2}')
    hangs=$([[ $rc -eq 142 || $rc -eq 137 ]] && echo 1 || echo 0)  # SIGALRM: an input over 10 s
  fi
  set -e
  found=$([[ $rc -eq 0 ]] && echo 0 || echo 1)
  [[ $rc -eq 0 ]] || status=1
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$t" "$mode" "$seconds" "${inputs:-0}" "$found" "${hangs:-0}" | tee -a "$out"
  [[ $rc -eq 0 ]] || tail -n 30 "$log"
done
echo "wrote $out"
exit $status
