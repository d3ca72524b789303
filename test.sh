#!/usr/bin/env bash
# README command 2: build and run the whole test suite through ctest. Warnings are errors
# when CI is set. Idempotent; fast when nothing changed.
set -euo pipefail
cd "$(dirname "$0")"
bash .ci/install-deps
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSTRAIGHTSTRIP_WERROR="$werror" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
