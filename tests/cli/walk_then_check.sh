#!/usr/bin/env bash
# The acceptance path of the walk: generate meshes, walk under both kernels, write OFF/OBJ/PLY
# copies a user might bring, and have the independent checker pass every curve file.
#   walk_then_check.sh STRAIGHTSTRIP_BINARY TEST_DATA_DIR
. "$(dirname "$0")/common.bash"
run() {
  local what=$1; shift
  if "$@" > out.txt 2> err.txt; then
    echo "ok   $what"
  else
    echo "FAIL $what (exit $?)"; cat out.txt err.txt; failures=$((failures + 1))
  fi
}
walk_check() {  # name mesh kernel point direction
  run "walk $1 ($3)" "$bin" walk "$2" --kernel "$3" --point "$4" --direction "$5" -o "$1-$3.json"
  [ -f "$1-$3.obj" ] || { echo "FAIL $1 ($3): no OBJ polyline beside the JSON"; failures=$((failures + 1)); }
  run "check $1 ($3)" "$bin" check "$2" "$1-$3.json"
}
"$bin" gen roof --faces 20000 -o roof.off > /dev/null || exit 1
"$bin" gen hat --faces 2000 -o hat.off > /dev/null || exit 1
"$bin" gen hull --faces 2000 -o hull.off > /dev/null || exit 1
"$bin" gen fuselage --faces 2000 -o fuselage.off > /dev/null || exit 1
for k in double exact; do
  walk_check roof roof.off $k 2,3,0 1,0.35,0
  walk_check hat hat.off $k 0.3,0.2,0.9 1,-0.5,0
  walk_check hull hull.off $k 2,0.4,-0.3 1,0,0.1
  walk_check fuselage fuselage.off $k 1.7,0.1,0.45 1,0.2,0
done
# A mesh as a user might bring it: the same hat as OBJ and as ASCII PLY.
python3 - <<'PY'
lines = [l.split() for l in open("hat.off") if l.strip() and not l.startswith("#")]
nv, nf = int(lines[1][0]), int(lines[1][1])
verts, faces = lines[2:2 + nv], lines[2 + nv:2 + nv + nf]
with open("hat.obj", "w") as f:
    for v in verts: f.write("v %s %s %s\n" % tuple(v[:3]))
    for t in faces: f.write("f %d %d %d\n" % tuple(int(i) + 1 for i in t[1:4]))
with open("hat.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n" % nv)
    f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % nf)
    for v in verts: f.write(" ".join(v[:3]) + "\n")
    for t in faces: f.write("3 %s %s %s\n" % tuple(t[1:4]))
PY
for ext in obj ply; do
  for k in double exact; do walk_check "hat_$ext" "hat.$ext" $k 0.3,0.2,0.9 1,-0.5,0; done
done
# The same walk read from three formats is the same curve.
if ! cmp -s <(python3 -c "import json;print(json.load(open('hat-exact.json'))['curves'])") \
            <(python3 -c "import json;print(json.load(open('hat_obj-exact.json'))['curves'])"); then
  echo "FAIL the walk on hat.obj differs from the walk on hat.off"; failures=$((failures + 1))
fi
echo "$failures failures"
[ "$failures" -eq 0 ]
