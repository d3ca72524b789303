# Real-world input: an ASCII STL tiles and `check` passes it; a soup with duplicate
# vertices and flipped faces is refused with the advice to use --repair, and with --repair
# tiles, saying on stderr what it changed, and `check --repair` passes the tiling. A walk whose
# S crosses itself names the crossing and the nearest good directions; --direction auto picks
# one whose S does not cross itself and says so.
. "$(dirname "$0")/common.bash"
"$bin" gen scan --faces 300 -o scan.off > /dev/null || fail "gen scan"
# The OFF as STL (ASCII) and as a soup OFF: every face its own three vertices, every third
# face turned over.
python3 - scan.off <<'PY' || fail "making the STL and the soup"
import sys
t = [l.split() for l in open(sys.argv[1]) if l.strip()]
nv, nf = int(t[1][0]), int(t[1][1])
pts = [l[:3] for l in t[2:2 + nv]]
faces = [[int(v) for v in l[1:4]] for l in t[2 + nv:2 + nv + nf]]
with open("scan.stl", "w") as out:
    out.write("solid scan\n")
    for f in faces:
        out.write(" facet normal 0 0 0\n  outer loop\n")
        for v in f:
            out.write("   vertex %s\n" % " ".join(pts[v]))
        out.write("  endloop\n endfacet\n")
    out.write("endsolid scan\n")
with open("soup.off", "w") as out:
    out.write("OFF\n%d %d 0\n" % (3 * nf, nf))
    for f in faces:
        for v in f:
            out.write(" ".join(pts[v]) + "\n")
    for i, f in enumerate(faces):
        a, b, c = 3 * i, 3 * i + 1, 3 * i + 2
        out.write("3 %d %d %d\n" % ((a, c, b) if i % 3 == 1 else (a, b, c)))
PY
if "$bin" tile scan.stl --width 0.2 --direction 0,1,0 -o stl.json > out.txt 2> err.txt; then
  "$bin" check scan.stl stl.json > check.txt 2>&1 || fail "check fails the STL's tiling: $(tail -2 check.txt)"
  grep -q "1984\|faces" out.txt || fail "tile of the STL printed no mesh line"
else
  fail "tile of the STL failed: $(tail -1 err.txt)"
fi

"$bin" tile soup.off --width 0.2 --direction 0,1,0 -o soup.json > out.txt 2> err.txt
rc=$?
[ "$rc" -eq 2 ] || fail "the soup without --repair: exit $rc, expected 2"
grep -q "rerun with --repair" err.txt || fail "the soup's refusal does not suggest --repair: $(cat err.txt)"
grep -q "would have merged" err.txt || fail "the soup's refusal does not say what --repair would do: $(cat err.txt)"
[ ! -e soup.json ] || fail "a refused soup left an output file"

if "$bin" tile soup.off --repair --width 0.2 --direction 0,1,0 -o soup.json > out.txt 2> err.txt; then
  grep -q "repair: merged [0-9]* vertices with exactly equal coordinates" err.txt || fail "--repair did not say it merged: $(cat err.txt)"
  grep -q "repair: reversed [0-9]* faces" err.txt || fail "--repair did not say it reversed faces: $(cat err.txt)"
  "$bin" check soup.off soup.json > check.txt 2>&1 && fail "check without --repair accepted the soup"
  "$bin" check --repair soup.off soup.json > check.txt 2>&1 || fail "check --repair fails the tiling: $(tail -2 check.txt)"
else
  fail "tile --repair of the soup failed: $(tail -1 err.txt)"
fi

# S crossing itself: a terrain with peaks of 0.8, from the centre along y.
"$bin" gen terrain --faces 400 --amplitude 0.8 -o terrain.off > /dev/null
"$bin" walk terrain.off --direction 0,1,0 -o w.json > out.txt 2> err.txt
rc=$?
[ "$rc" -eq 1 ] || fail "the self-crossing walk: exit $rc, expected 1"
grep -q "crosses itself in face [0-9]* at (" err.txt || fail "the crossing is not named: $(cat err.txt)"
grep -q "nearest directions whose S does not cross itself: [+-][0-9]*° (" err.txt ||
  fail "no good directions named: $(cat err.txt)"
if "$bin" walk terrain.off --direction auto -o w.json > out.txt 2> err.txt; then
  grep -q "^direction auto: .* degrees from x" out.txt || fail "--direction auto did not say what it picked: $(cat out.txt)"
else
  fail "walk --direction auto failed: $(tail -1 err.txt)"
fi
exit $((failures > 0))
