#!/usr/bin/env bash
# `view` and `serve` refuse what they cannot show (docs/serve_api.md): a tiling of another
# mesh, a file that is not JSON or not a straightstrip file, a bad mesh, a port already taken;
# each with exit status 2, a message naming the problem, and no output file.
# usage: bash view_bad_inputs.sh STRAIGHTSTRIP TEST_DATA_DIR
source "$(dirname "$0")/common.bash"
data=${2:?usage: view_bad_inputs.sh STRAIGHTSTRIP TEST_DATA_DIR}

"$bin" gen grid --faces 50 -o small.off > /dev/null
"$bin" gen grid --faces 200 -o large.off > /dev/null
"$bin" walk small.off --point 0.5,0.5,0 --direction 1,0.1,0 -o walk.json > /dev/null
echo '{"curves": [' > broken.json
echo '{"format": "something.else"}' > other.json

# arguments | words the error line must contain
cases=(
  "view large.off walk.json -o v.html|walk.json was made on a mesh of && vertices && large.off has"
  "view small.off broken.json -o v.html|broken.json: not JSON"
  "view small.off other.json -o v.html|other.json: not a tiling, curve or bound file"
  "view small.off missing.json -o v.html|cannot read 'missing.json'"
  "view $data/bad/closed.off -o v.html|has no boundary"
  "serve $data/bad/closed.off --port 0|has no boundary"
)
for c in "${cases[@]}"; do
  read -r -a args <<< "${c%%|*}"
  words=${c#*|}
  "$bin" "${args[@]}" > out.txt 2> err.txt
  status=$?
  [ "$status" -eq 2 ] || fail "${args[*]}: exit $status, expected 2"
  [ -e v.html ] && fail "${args[*]}: wrote v.html"
  while [ -n "$words" ]; do
    word=${words%% && *}
    grep -qF -- "$word" err.txt || fail "${args[*]}: stderr lacks '$word': $(cat err.txt)"
    [ "$word" = "$words" ] && break
    words=${words#* && }
  done
done

# The page of the walk: written, self-contained (no http(s) URL loads anything).
"$bin" view small.off walk.json -o v.html > /dev/null || fail "view of a walk failed"
# The document is deflated and base64-encoded in the page's data (docs/serve_api.md).
python3 - v.html walk.json <<'PY' || fail "v.html lacks the walk's document"
import base64, json, re, sys, zlib
page = open(sys.argv[1]).read()
data = json.loads(re.search(r'<script id="ss-data" type="application/json">(.*?)</script>', page, re.S).group(1))
doc, walk = json.loads(zlib.decompress(base64.b64decode(data["document"]))), json.load(open(sys.argv[2]))
# S's points as the walk wrote them, to the nine significant digits the page keeps.
points = lambda d: [x for segment in d["curves"][0]["segments"] for p in segment for x in p["xyz"]]
same = len(points(doc)) == len(points(walk)) and all(abs(a - b) <= 1e-8 * max(1, abs(b)) for a, b in zip(points(doc), points(walk)))
sys.exit(not (doc["format"] == "straightstrip.tiling.v1" and len(doc["curves"]) == len(walk["curves"]) and same))
PY
grep -Eq '(src|href)="https?:' v.html && fail "v.html loads something over the network"

# A port already taken: serve says so and ends with 2.
"$bin" serve small.off --port 0 > first.txt 2>&1 &
first=$!
for _ in $(seq 50); do grep -q 'http://127.0.0.1:' first.txt && break; sleep 0.1; done
port=$(grep -o '127\.0\.0\.1:[0-9]*' first.txt | cut -d: -f2)
if [ -n "$port" ]; then
  timeout 20 "$bin" serve small.off --port "$port" > out.txt 2> err.txt
  status=$?
  [ "$status" -eq 2 ] || fail "serve on a taken port: exit $status, expected 2"
  grep -q "cannot listen on 127.0.0.1:$port" err.txt || fail "serve on a taken port: $(cat err.txt)"
else
  fail "the first serve did not start: $(cat first.txt)"
fi
kill "$first"
wait "$first" 2> /dev/null

[ "$failures" -eq 0 ] && echo "view_bad_inputs: all passed"
exit "$failures"
