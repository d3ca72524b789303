#!/usr/bin/env bash
# Bad mesh files on the command line (docs/algorithm.md §0: refused with a clear message, never a
# crash): each must end with exit status 2, exactly one line on stderr naming the element at
# fault, and no output file.
#
# usage: bash bad_inputs.sh /path/to/straightstrip /path/to/tests/data
set -u

binary=${1:?usage: bad_inputs.sh STRAIGHTSTRIP TEST_DATA_DIR}
data=${2:?usage: bad_inputs.sh STRAIGHTSTRIP TEST_DATA_DIR}
bad="$data/bad"

# file | words the error line must contain (each separated by " && ")
cases=(
  "nonmanifold_edge.off|edge (1, 2) is shared by 3 faces && not a 2-manifold"
  "nonmanifold_vertex.off|vertex 2 (line 6) is not a manifold vertex"
  "inconsistent_orientation.off|edge (1, 2) && not consistently oriented"
  "two_components.off|2 connected components && face 1 (line 11)"
  "closed.off|has no boundary"
  "hole.off|2 boundary loops && vertex 6 (line 10) && holes are not supported"
  "zero_area.off|face 1 (line 10) has zero area"
  "nan.off|nan.off:7: vertex 4: coordinate 'nan'"
  "inf.obj|inf.obj:4: vertex 2: coordinate 'inf'"
  "unreferenced.off|vertex 3 (line 6) is not a corner of any face"
  "duplicate_vertex.off|vertex 4 (line 8) has the same coordinates as vertex 1 (line 5)"
  "truncated.off|truncated.off:8: the file ends after 2 faces"
  "truncated_binary.ply|the data ends inside vertex 2"
  "quad.off|face 0 (line 7) is a 4-gon && --triangulate"
  "index_out_of_range.obj|index_out_of_range.obj:5: face 1: vertex index 5 is out of range"
  "garbage.ply|garbage.ply:1: && 'ply'"
  "missing_file.off|missing_file.off: cannot open the file"
)

work=$(mktemp -d "${TMPDIR:-/tmp}/straightstrip_bad_inputs.XXXXXX")
trap 'rm -rf "$work"' EXIT

failures=0
for entry in "${cases[@]}"; do
  file=${entry%%|*}
  words=${entry#*|}
  dir="$work/${file//./_}"
  mkdir -p "$dir"
  (cd "$dir" && "$binary" walk "$bad/$file" --point 0,0,0 --direction 1,0,0 -o OUT.json \
      >stdout.txt 2>stderr.txt)
  status=$?
  problems=()
  [[ $status -eq 2 ]] || problems+=("exit status $status, expected 2")
  lines=$(wc -l <"$dir/stderr.txt")
  [[ $lines -eq 1 ]] || problems+=("$lines lines on stderr, expected 1")
  message=$(head -n 1 "$dir/stderr.txt")
  [[ $message == "straightstrip: error: "* ]] || problems+=("stderr does not start with 'straightstrip: error: '")
  rest=$words
  while [[ -n $rest ]]; do
    word=${rest%% && *}
    [[ $rest == *" && "* ]] && rest=${rest#* && } || rest=""
    [[ $message == *"$word"* ]] || problems+=("stderr lacks '$word'")
  done
  [[ ! -e $dir/OUT.json ]] || problems+=("OUT.json was written")
  if [[ ${#problems[@]} -eq 0 ]]; then
    echo "ok   $file: $message"
  else
    failures=$((failures + 1))
    echo "FAIL $file: $(IFS=';'; echo "${problems[*]}")"
    sed 's/^/       stderr: /' "$dir/stderr.txt"
  fi
done

if [[ $failures -gt 0 ]]; then
  echo "$failures of ${#cases[@]} bad-input cases failed"
  exit 1
fi
echo "all ${#cases[@]} bad-input cases passed"
