#!/usr/bin/env bash
# The exact kernel's price: each mesh under both kernels in one run, the ratio exact/double of
# `tile`'s seconds and of `bound`'s stages (walk, windows, upper bound), and each run's peak
# memory, written to bench/results/exact_ratio-<time>.tsv (docs/exactness.md §3; issue 23's
# targets: ≤ 20× on curved meshes, ≤ 5× on flat ones).
#   bench/exact_ratio.sh [set]    set: grids (default: the flat grids), regular (thesis App. A:
#                                 the 17², 33² and 65² grids from their centre along a row and
#                                 along the diagonal, δ 4 spacings; STRAIGHTSTRIP_REGULAR="17 33
#                                 65 129" chooses the sizes), curved (roof, hull, fuselage, hat
#                                 at STRAIGHTSTRIP_FACES, default 1000), all
# Every exact run is bounded by STRAIGHTSTRIP_TIMEOUT seconds (default 600) and
# STRAIGHTSTRIP_MEMORY KB of address space (default 4 GB); a run stopped by either is written
# with status "timeout" or "failed", and its ratio as a lower bound (">").
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/lib.sh
bin=$(realpath "${STRAIGHTSTRIP_BIN:-build/straightstrip}")
set_name=${1:-grids}
timeout_s=${STRAIGHTSTRIP_TIMEOUT:-600}
memory_kb=${STRAIGHTSTRIP_MEMORY:-4000000}
faces=${STRAIGHTSTRIP_FACES:-1000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=bench/results/exact_ratio-$(date -u +%Y%m%dT%H%M%S).tsv

# name|gen arguments|tile arguments
cases=()
if [ "$set_name" = grids ] || [ "$set_name" = all ]; then
  cases+=("grid 32, S (1,0.2)|grid --faces 32|--point 0.31,0.47,0 --direction 1,0.2,0 --width 0.1"
          "grid 200, S (1,0.2)|grid --faces 200|--point 0.31,0.47,0 --direction 1,0.2,0 --width 0.1"
          "grid 800, S (1,0.2)|grid --faces 800|--point 0.31,0.47,0 --direction 1,0.2,0 --width 0.1"
          "grid 16x16, S along a row|grid --faces 512|--point 0.5,0.5,0 --direction 1,0,0 --width 0.25"
          "grid 16x16, S along the diagonal|grid --faces 512|--point 0.5,0.5,0 --direction 1,1,0 --width 0.25")
fi
if [ "$set_name" = regular ] || [ "$set_name" = all ]; then
  for n in ${STRAIGHTSTRIP_REGULAR:-17 33 65}; do
    cells=$((n - 1))
    delta=$(python3 -c "print(4 / $cells)")
    cases+=("grid ${n}², S along a row|grid --faces $((2 * cells * cells))|--point 0.5,0.5,0 --direction 1,0,0 --width $delta"
            "grid ${n}², S along the diagonal|grid --faces $((2 * cells * cells))|--point 0.5,0.5,0 --direction 1,1,0 --width $delta")
  done
fi
if [ "$set_name" = curved ] || [ "$set_name" = all ]; then
  cases+=("roof $faces|roof --undulation 0.1 --faces $faces|--width 0.1 --point 0.11,0.05,0.99 --direction 1,0.07,0"
          "hull $faces|hull --faces $faces|--width 0.1 --point 0.11,0.05,0.99 --direction 1,0.07,0"
          "fuselage $faces|fuselage --faces $faces|--width 0.1 --point 1.7,0.13,0.05 --direction 1,0.05,0.02"
          "hat $faces|hat --faces $faces|--width 0.1 --point 0.11,0.05,0.99 --direction 1,0.07,0")
fi

# Runs one command, prints "status seconds peak_kb" (seconds from the file's stats).
measure() {  # json command...
  local json=$1
  shift
  local status=ok
  (ulimit -v "$memory_kb"; /usr/bin/time -f "%M" -o "$work/time" timeout "$timeout_s" "$bin" "$@" -o "$json" \
     > /dev/null 2> "$work/err") || status=$?
  case $status in ok) ;; 124) status=timeout ;; *) status=failed ;; esac
  echo "$status $(tail -1 "$work/time" 2>/dev/null || echo 0)"
}

field() {  # json key
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['stats'].get(sys.argv[2], 'nan'))" "$1" "$2" 2>/dev/null || echo nan
}

ratio() {  # exact double exact_status
  python3 -c "
import sys; e, d, s = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
print('nan' if d <= 0 or e != e else ('>' if s != 'ok' else '') + '%.1f' % (e / d))" "$1" "$2" "$3"
}

{
  bench_header mesh faces stage double_s exact_s ratio exact_status double_peak_mb exact_peak_mb \
    exact_refined_signs exact_field_zeros exact_core_signs
  for c in "${cases[@]}"; do
    IFS='|' read -r name gen args <<< "$c"
    read -r -a gen_a <<< "$gen"
    read -r -a args_a <<< "$args"
    "$bin" gen "${gen_a[@]}" -o "$work/mesh.off" > /dev/null
    n=$(sed -n 2p "$work/mesh.off" | cut -d' ' -f2)
    for cmd in bound tile; do
      extra=()
      [ "$cmd" = bound ] && extra=(--side 1)
      read -r ds dm <<< "$(measure "$work/d.json" "$cmd" "$work/mesh.off" "${args_a[@]}" "${extra[@]}" --kernel double)"
      read -r es em <<< "$(measure "$work/e.json" "$cmd" "$work/mesh.off" "${args_a[@]}" "${extra[@]}" --kernel exact)"
      [ "$es" = ok ] || echo "$name: exact $cmd $es" >&2
      if [ "$cmd" = bound ]; then stages="seconds_walk seconds_windows seconds_upper_bound"; else stages=seconds; fi
      for st in $stages; do
        d=$(field "$work/d.json" "$st")
        if [ "$es" = ok ]; then e=$(field "$work/e.json" "$st"); else e=$timeout_s; fi
        label=$cmd${st#seconds}
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$n" "$label" "$d" "$e" "$(ratio "$e" "$d" "$es")" "$es" \
          $((dm / 1024)) $((em / 1024)) "$(field "$work/e.json" exact_refined_signs)" \
          "$(field "$work/e.json" exact_field_zeros)" "$(field "$work/e.json" exact_core_signs)"
      done
      rm -f "$work"/d.* "$work"/e.*
    done
  done
} > "$out"
echo "wrote $out" >&2
