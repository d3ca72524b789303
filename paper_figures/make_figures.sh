#!/usr/bin/env bash
# Regenerates the thesis' Table 5.1 and figures (1.1, 2.1, 2.2, 3.2, 5.1-5.3, 5.7) into
# paper_figures/out/ from a built tree, with index.html putting each beside its thesis number,
# caption and the commands that made it (commands.txt: the commit and every command with its
# output). The thesis' meshes are not available: every row and figure uses the closest
# synthetic analogue from `straightstrip gen`, and says which.
#   paper_figures/make_figures.sh [--quick] [--out DIR] [BUILD_DIR (default ./build)]
# --quick: small meshes (a few hundred faces), same files and picture sizes, about two minutes:
# what the test suite runs (paper_figures/test_figures.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
out=paper_figures/out
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --out) out=$2; shift ;;
    -*) echo "make_figures.sh: unknown option $1" >&2; exit 2 ;;
    *) build=$1 ;;
  esac
  shift
done
bin=$build/straightstrip
baseline=$build/paper_figures/parameter_lines
py=${PYTHON:-/usr/bin/python3}  # Debian's, with python3-matplotlib and python3-numpy
chromium=${CHROMIUM:-chromium}
[ -x "$bin" ] || { echo "make_figures.sh: no $bin (build the tree first)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log=$out/commands.txt
manifest=$work/manifest.tsv
machine="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//') ($(nproc) cores)"
start=$(date +%s)
load_start=$(cut -d' ' -f1 /proc/loadavg)
# Asked before the log is written: the log itself is a tracked file, and truncating it would
# count as an uncommitted change.
commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
{
  echo "commit $commit, $(date -u '+%F %T UTC')"
  echo "machine: $machine; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "mode: $([ $quick = 1 ] && echo quick || echo full)"
} > "$log"

# run FIG CMD...: runs a command, logs it (and its output) and files it under figure FIG.
run() {
  local fig=$1
  shift
  echo "+ $*" >> "$log"
  printf 'command\t%s\t%s\n' "$fig" "$*" >> "$manifest"
  "$@" >> "$log" 2>&1
}
caption() { printf 'caption\t%s\t%s\n' "$1" "$2" >> "$manifest"; }
has_shape() { $bin gen --list | grep -q "^$1:"; }
mesh() {  # mesh FILE FIG gen-args...: one generated mesh (kept in the work folder)
  local file=$1 fig=$2
  shift 2
  run "$fig" $bin gen "$@" -o "$work/$file"
}
F() { [ $quick = 1 ] && echo "$2" || echo "$1"; }  # F FULL QUICK: a face count per mode
render() { run "$1" "$py" paper_figures/figures.py "${@:2}"; }

# ---------------------------------------------------------------------------------------
# Table 5.1: the thesis' rows beside ours on the closest analogue at the thesis' face count.
rows=$work/rows.tsv
printf 'mesh\tthesis_faces\tthesis_seconds\tthesis_usage\tanalogue\tfaces\tseconds\tstrips\tsevered_curves\tusage\tworst_ratio\tcheck\tnote\n' > "$rows"
row() {  # row MESH THESIS_FACES THESIS_SECONDS THESIS_USAGE ANALOGUE NOTE gen-args...
  local name=$1 tf=$2 ts=$3 tu=$4 analogue=$5 note=$6
  shift 6
  local key
  key=$(echo "$name" | tr -c 'a-zA-Z0-9\n' _)
  if ! run table-5.1 $bin gen "$@" --faces "$(F "$tf" 400)" -o "$work/t_$key.off"; then
    printf '%s\t%s\t%s\t%s\t%s\t\t\t\t\t\t\t\t%s\n' "$name" "$tf" "$ts" "$tu" "$analogue" \
      "not produced: gen failed ($(tail -1 "$log" | sed 's/^straightstrip: error: //' | cut -c1-200))" >> "$rows"
    return
  fi
  if ! run table-5.1 $bin tile "$work/t_$key.off" --width 0.1 -o "$work/t_$key.json"; then
    printf '%s\t%s\t%s\t%s\t%s\t\t\t\t\t\t\t\t%s\n' "$name" "$tf" "$ts" "$tu" "$analogue" \
      "not produced: tile failed: $(tail -1 "$log" | sed -e 's/^straightstrip: error: //' -e 's/ (its upper bound.*$//' | cut -c1-200) (the whole message is in commands.txt)" >> "$rows"
    return
  fi
  local verdict=pass
  run table-5.1 $bin check "$work/t_$key.off" "$work/t_$key.json" --json "$work/t_$key.check.json" || verdict=fail
  "$py" - "$work/t_$key.json" "$work/t_$key.check.json" "$verdict" "$name" "$tf" "$ts" "$tu" "$analogue" "$note" >> "$rows" <<'PY'
import json, sys
t, c = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print("\t".join(str(x) for x in sys.argv[4:8] + [sys.argv[8], t["mesh"]["faces"], "%.2f" % t["stats"]["seconds"],
      len(t["strips"]), t["stats"].get("severed_curves", 0), "%.1f" % (100 * t["material_usage"]),
      "%.4f" % c["checks"]["width"]["figures"]["worst_ratio"], sys.argv[3], sys.argv[9]]))
PY
}
caption table-5.1 "Thesis Table 5.1 (its rows: 2.6 GHz Pentium 4, seconds, material usage) beside this implementation's \
tile (double kernel, δ = 0.1, from the bounding-box centre along x) on synthetic analogues of the thesis' meshes at \
its face counts, seconds on $machine (load average $load_start at the start of the run, $(cut -d' ' -f1 /proc/loadavg) after the table; above the \
core count the seconds are pessimistic). worst d/δ and the verdict \
are check's. The meshes differ: the thesis' are scans and models, ours are generated."
if has_shape scan; then
  row Skull 1000 "<1" 71 "gen scan (a dome with ripples, jittered, irregular)" "" scan
else
  row Skull 1000 "<1" 71 "gen hat" "gen scan absent when run: the hat, without jitter" hat
fi
row Hood 1000 "<1" 86 "gen hood" "" hood
row Hat 4600 3 59 "gen hat" "" hat
row "Taller hat" 4600 3 65 "gen taller_hat" "" taller_hat
if has_shape terrain; then
  row Face 6100 4 66 "gen terrain (smooth peaks and pits)" "" terrain
else
  row Face 6100 4 66 "gen jittered_grid --jitter 0.3" "gen terrain absent when run: a flat jittered grid" \
    jittered_grid --jitter 0.3
fi
row "Ship hull" 7800 5 79 "gen hull" "" hull
row "Plane fuselage" 9700 15 81 "gen fuselage" "" fuselage
row "Synthetic roof" 19600 20 75 "gen roof (domes 0.15)" "" roof
render table-5.1 table "$rows" --md "$out/table-5.1.md" --csv "$out/table-5.1.csv" --machine "$machine"

# ---------------------------------------------------------------------------------------
# Fig. 1.1: the ship hull tiled, (a) in 3D, (b) its strips' width profiles.
mesh hull.off fig-1.1a hull --faces "$(F 2000 400)"
run fig-1.1a $bin tile "$work/hull.off" --width 0.1 -o "$work/hull.json"
run fig-1.1a $bin bound "$work/hull.off" --width 0.1 -o "$work/hull_bound.json"
render fig-1.1a tiling "$work/hull.off" "$work/hull.json" --bound "$work/hull_bound.json" --size 1200x900 \
  --elev -20 --azim -55 -o "$out/fig-1.1a.png"
caption fig-1.1a "Thesis Fig. 1.1(a): straight strip tiling of a ship hull. Here the synthetic hull (gen hull) tiled \
at δ = 0.1, seen from below the waterline: the point p (red dot) and the source geodesic S along x (thick blue), \
S's upper bound U on side +1 (red, from bound), the neighbours (dark blue) and the strips, coloured by the two \
curves nearest to each face. The thesis shows U during the search for S's first neighbour; here beside the \
finished tiling."
render fig-1.1b profiles "$work/hull.json" --size 1200x900 --strips 6 -o "$out/fig-1.1b.png"
caption fig-1.1b "Thesis Fig. 1.1(b): strip widths over δ-wide material rectangles (yellow). Here six strips of \
the hull tiling of (a), their width profiles (tile's width_profile, docs/algorithm.md §15) in blue; the height \
is exaggerated against the length."

# ---------------------------------------------------------------------------------------
# Fig. 2.1: the parameterisation baseline (LSCM, ARAP) against the tiling, on the roof and the hat.
mesh roof.off fig-2.1 roof --faces "$(F 2000 400)" --undulation 0.1
mesh hat.off fig-2.1 hat --faces "$(F 2000 400)"
items=()
for m in roof hat; do
  run fig-2.1 $bin tile "$work/$m.off" --width 0.1 -o "$work/${m}_ours.json"
  run fig-2.1 $bin check "$work/$m.off" "$work/${m}_ours.json" --json "$work/${m}_ours.check.json" || true
  for method in lscm arap; do
    if [ -x "$baseline" ]; then
      run fig-2.1 "$baseline" "$work/$m.off" --method $method --width 0.1 -o "$work/${m}_$method.json" \
        --report "$work/${m}_$method.check.json"
      items+=("$work/$m.off" "$work/${m}_$method.json" "$work/${m}_$method.check.json" "$m: $method lines δ apart")
    fi
  done
  items+=("$work/$m.off" "$work/${m}_ours.json" "$work/${m}_ours.check.json" "$m: straight strip tiling")
done
render fig-2.1 baseline "${items[@]}" --size 1800x1200 --columns 3 --elev 40 --azim -65 -o "$out/fig-2.1.png"
caption fig-2.1 "Thesis Fig. 2.1: a parameterisation's straight lines mapped back to the surface give strips that \
are not straight. The thesis used ABF on a hemisphere; here CGAL's LSCM and ARAP on the hat (hemisphere) and the \
roof (domes 0.1), lines δ = 0.1 apart in the parameter domain (scaled to the surface's area, u along x), judged by \
check like any tiling: red where its width test fails (d/δ > 1). Right: this implementation on the same mesh. \
The baseline's usage counts δ-wide material and so overstates it wherever its strips are wider than δ."

# ---------------------------------------------------------------------------------------
# Fig. 2.2: the hemisphere's great arcs, severed near their common poles.
run fig-2.2 $bin tile "$work/hat.off" --width 0.1 --point 0,0,1 --direction 1,0,0 -o "$work/hat_pole.json"
render fig-2.2 panel "$work/hat.off" "$work/hat_ours.json" "(a) from the bounding-box centre along x" \
  "$work/hat.off" "$work/hat_pole.json" "(b) from the pole vertex along x" \
  --size 1600x850 --columns 2 --elev 55 --azim -60 -o "$out/fig-2.2.png"
caption fig-2.2 "Thesis Fig. 2.2: a hemisphere tiled along great arcs with common poles. Here the hat (gen hat) \
at δ = 0.1: the neighbours converge on the source's poles and are severed there (thesis 3.5), in (b) from the \
pole vertex, where S runs along edges."

# ---------------------------------------------------------------------------------------
# Fig. 3.2: windows, the upper bound U and convex corners, unfolded around one corner.
mesh hat300.off fig-3.2 hat --faces 300
run fig-3.2 $bin bound "$work/hat300.off" --width 0.2 -o "$work/bound.json"
cp "$work/bound.svg" "$out/fig-3.2.svg"
svg_png() {  # svg_png FIG SVG PNG WxH: a headless Chromium screenshot of an SVG or HTML page
  local profile
  profile=$(mktemp -d)
  run "$1" timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars \
    --user-data-dir="$profile" --screenshot="$(realpath "$3")" --window-size="$4" "file://$(realpath "$2")"
  rm -rf "$profile"
}
svg_png fig-3.2 "$out/fig-3.2.svg" "$out/fig-3.2.png" 900,1050
caption fig-3.2 "Thesis Fig. 3.2: windows from the source S (blue) and the upper bound U (red) at δ, with its \
convex corners (red dots). Here bound's unfolding of the faces around the first convex corner on a 300-face hat \
at δ = 0.2 (a coarse mesh, so that the corners show), its linear windows shaded blue and those skipped as dominated hatched; no vertex window falls in this view (bound draws them orange where one does)."

# ---------------------------------------------------------------------------------------
# Figs. 5.1-5.3: the thesis' three experiments on the roof.
items=()
for d in 0.03 0.06 0.1 0.15 0.2 0.3; do
  mesh "roof_$d.off" fig-5.1 roof --faces "$(F 2000 400)" --undulation $d
  run fig-5.1 $bin tile "$work/roof_$d.off" --width 0.1 -o "$work/roof_$d.json"
  items+=("$work/roof_$d.off" "$work/roof_$d.json" "domes $d")
done
render fig-5.1 panel "${items[@]}" --mark-transition --size 1800x1250 --columns 3 --elev 50 --azim -70 \
  -o "$out/fig-5.1.png"
caption fig-5.1 "Thesis Fig. 5.1: increasing undulation with p, v and δ fixed gives an abrupt transition from \
unsevered to severed tilings. Here the synthetic roof (gen roof, 3 × 4 domes) with dome heights 0.03 … 0.3, \
δ = 0.1 from the centre along x; the first severed tiling is marked. The thesis shows two of these."
mesh roof15.off fig-5.2 roof --faces "$(F 2000 400)" --undulation 0.15
run fig-5.2 $bin tile "$work/roof15.off" --width 0.1 --direction 1,0.5,0 -o "$work/roof15_a.json"
run fig-5.2 $bin tile "$work/roof15.off" --width 0.1 --direction 0,1,0 -o "$work/roof15_b.json"
render fig-5.2 panel "$work/roof15.off" "$work/roof15_a.json" "(a) v = (1, 0.5, 0), across the domes" \
  "$work/roof15.off" "$work/roof15_b.json" "(b) v = (0, 1, 0), along the rows of four domes" \
  --size 1600x850 --columns 2 --elev 50 --azim -70 -o "$out/fig-5.2.png"
caption fig-5.2 "Thesis Fig. 5.2: on the same surface at the same δ, an orientation that sends the curves through \
several domes in a row severs them. Here the roof with domes 0.15 at δ = 0.1, from its centre in two directions."
run fig-5.3 $bin tile "$work/roof_0.1.off" --width 0.05 -o "$work/roof_0.1_half.json"
render fig-5.3 panel "$work/roof_0.1.off" "$work/roof_0.1.json" "(a) δ = 0.1" \
  "$work/roof_0.1.off" "$work/roof_0.1_half.json" "(b) δ = 0.05" \
  --size 1600x850 --columns 2 --elev 50 --azim -70 -o "$out/fig-5.3.png"
caption fig-5.3 "Thesis Fig. 5.3: once a tiling without severing is found, halving δ does not introduce severing. \
Here the roof with domes 0.1, along x, δ = 0.1 and δ = 0.05."

# ---------------------------------------------------------------------------------------
# Fig. 5.7: seconds against faces, the bench ladders (bench/tile_table.sh's latest results
# with fitted exponents) and the thesis' eight points.
ladder=$(grep -l '^# fit:' bench/results/tile_table-*.tsv | sort | tail -1)
render fig-5.7 timing --bench "$ladder" --table "$out/table-5.1.csv" --size 1400x850 -o "$out/fig-5.7.png"
caption fig-5.7 "Thesis Fig. 5.7: Table 5.1's run times against the claimed O(n^1.5). Here the thesis' eight points \
(triangles, its fitted exponent dashed), the double kernel's ladders from $ladder (dots, each with its fitted \
exponent) and this run's Table 5.1 rows (squares), with an n^1.5 guide. Different machines: compare slopes, \
not heights."

# ---------------------------------------------------------------------------------------
elapsed=$(( $(date +%s) - start ))
# CPU time of every command so far (bash's `times`, children's user and system): on a shared
# machine the wall time overstates what the run needs alone.
times > "$work/times.txt"  # not in a pipeline: a subshell would report its own (zero) times
cpu=$(tail -1 "$work/times.txt" | awk '{ split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%d", u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
echo "elapsed: ${elapsed} s wall, ${cpu} s CPU (before index.html)" >> "$log"
render index index --manifest "$manifest" --out "$out" --work "$work" --elapsed "$elapsed" --cpu "$cpu" \
  --machine "$machine" \
  --mode "$([ $quick = 1 ] && echo quick || echo full)"
svg_png index "$out/index.html" "$out/index.png" 1400,2400
echo "wrote $out (${elapsed} s wall, ${cpu} s CPU)"
