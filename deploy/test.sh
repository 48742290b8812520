#!/usr/bin/env bash
# The whole test suite from a fresh clone: install dependencies, configure, build once, run
# every test kind except benchmarks. Extra arguments go to ctest (e.g. -L unit).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
bash deploy/install-deps.sh
bash deploy/js-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build -LE bench --output-on-failure -j"$jobs" "$@"
