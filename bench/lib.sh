# Shared by the bench scripts: the header every results file starts with (machine, compiler,
# build type, commit), so that numbers never travel without the machine that made them.
bench_header() {  # columns...
  echo "# cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //') ($(nproc) cores)"
  local cache
  cache="$(dirname "${bin:-build/straightstrip}")/CMakeCache.txt"  # the build the scripts' binary came from
  echo "# compiler: $(c++ --version | head -1); build: $(grep -m1 CMAKE_BUILD_TYPE "$cache" 2>/dev/null || echo unknown)"
  echo "# commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  # The allocator decides no result but up to half the exact kernel's time (CMakeLists.txt).
  echo "# allocator: $(ldd "${bin:-build/straightstrip}" 2>/dev/null | grep -o 'libjemalloc[^ ]*' | head -1 | grep . || echo 'glibc malloc')"
  local IFS=$'\t'
  echo "$*"
}

# A tiling file without its measurements (the fields "seconds*" and "peak_*"), so that two
# runs or two builds compare byte for byte: IN is rewritten, or written to OUT when given.
strip_measurements() {  # IN [OUT]
  python3 - "$1" "${2:-$1}" <<'PY'
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not k.startswith(("seconds", "peak_"))}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
with open(sys.argv[1]) as f:
    doc = json.load(f)
with open(sys.argv[2], "w") as f:
    json.dump(strip(doc), f, indent=1, sort_keys=True)
    f.write("\n")
PY
}
