# Sourced by the CLI test scripts (not itself a test: ctest runs cli/*.sh): the binary from the
# first argument, a scratch directory removed on exit and made the working directory, a failure
# counter and `fail MESSAGE`.
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
