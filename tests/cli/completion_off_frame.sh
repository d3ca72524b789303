#!/usr/bin/env bash
# Where U's completion (docs/algorithm.md §3.3) runs farther than δ from the boundary, a failed
# search says so (§4.1, the bowl): on the 968-face paraboloid at δ 0.1 along x, side 1 stops
# beyond curve 3, and the message gives the farthest completion point's distance from the
# boundary in δ. The figure is recomputed here from the partial file's U and the OFF's
# boundary edges (edges of one face only), in space, independently of the program.
#   completion_off_frame.sh STRAIGHTSTRIP_BINARY
. "$(dirname "$0")/common.bash"
"$bin" gen paraboloid --faces 1000 -o bowl.off > /dev/null || fail "gen"
"$bin" tile bowl.off --width 0.1 -o t.json --keep-partial p.json > /dev/null 2> err.txt
code=$?
[ $code -eq 1 ] || fail "exit $code, expected 1: $(cat err.txt)"
said=$(sed -n 's/.*its completion along the boundary runs up to \([0-9.]*\) δ from the boundary in space, so it does not frame R there.*/\1/p' err.txt)
[ -n "$said" ] || fail "the message does not name the completion: $(cat err.txt)"
python3 - bowl.off p.json "$said" <<'PY' || fail "the figure said ($said δ) is not the partial file's"
import collections, json, math, sys
lines = [l.split() for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
nv, nf = int(lines[1][0]), int(lines[1][1])
V = [tuple(map(float, l[:3])) for l in lines[2:2 + nv]]
count = collections.Counter()
for l in lines[2 + nv:2 + nv + nf]:
    a, b, c = map(int, l[1:4])
    for e in ((a, b), (b, c), (c, a)):
        count[tuple(sorted(e))] += 1
rim = [e for e, n in count.items() if n == 1]
def seg(y, a, b):
    ab = [b[k] - a[k] for k in range(3)]; ay = [y[k] - a[k] for k in range(3)]
    t = max(0.0, min(1.0, sum(ab[k] * ay[k] for k in range(3)) / sum(v * v for v in ab)))
    return math.sqrt(sum((ay[k] - t * ab[k]) ** 2 for k in range(3)))
f = json.load(open(sys.argv[2]))["failure"]
pts = [p["xyz"] for p in f["upper_bound"] if p["completion"]]
far = max(min(seg(y, V[a], V[b]) for a, b in rim) for y in pts)
said = float(sys.argv[3])
assert far > 0.1, far                                  # farther than δ: the case the message names
assert abs(far / 0.1 - said) <= 0.005 * said, (far / 0.1, said)  # the message rounds to 3 digits
PY
[ "$failures" -eq 0 ] && echo "ok a failure names U's completion where it runs farther than δ from the boundary"
exit "$failures"
