#!/usr/bin/env bash
# The whole test suite from a fresh clone: install dependencies, build once with GCC and run
# every test kind except benchmarks (unit, integration, fault, security, browser); then build
# and install the Debian packages and run them from their installed paths; then the sanitizer
# job (clang-14 ASan+UBSan build of the unit and integration tests, and the bounded fuzz runs).
#
# Extra arguments go to the first ctest run (e.g. -L unit). HANDPICK_PACKAGE_JOB=0 and
# HANDPICK_SANITIZE_JOB=0 skip the package and sanitizer jobs (they need root / take longest).
#
# Both builds go through ccache with a cache outside the clone (~/.cache/handpick-ccache), so a
# machine that runs CI again recompiles only what changed; CCACHE_DISABLE=1 measures a cold run.
# Depend mode hashes the compiler's own dependency list, so a miss costs no extra preprocessing.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
SECONDS=0
bash deploy/install-deps.sh
bash deploy/js-deps.sh
export CCACHE_DIR=${CCACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/handpick-ccache}
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true CCACHE_DEPEND=true
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-4G}
# "N hits, M misses" since the start of this run.
cache_summary() {
  ccache --print-stats | awk -F'\t' '$1 ~ /^(direct|preprocessed)_cache_hit$/ {hit += $2}
    $1 == "cache_miss" {miss = $2} END {printf "ccache: %d hits, %d misses", hit, miss}'
}
ccache --zero-stats >/dev/null
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
cmake --build build -j"$jobs"
echo "test.sh: build done at ${SECONDS} s ($(cache_summary))"
ctest --test-dir build -LE bench --output-on-failure -j"$jobs" "$@"
echo "test.sh: tests done at ${SECONDS} s"
if [[ ${HANDPICK_PACKAGE_JOB:-1} == 1 ]]; then
  bash deploy/ci/package.sh build
  echo "test.sh: packages done at ${SECONDS} s"
fi
if [[ ${HANDPICK_SANITIZE_JOB:-1} == 1 ]]; then
  HANDPICK_FUZZ_SECONDS=${HANDPICK_FUZZ_SECONDS:-15} bash deploy/ci/sanitize.sh
  echo "test.sh: sanitizer job done at ${SECONDS} s ($(cache_summary), both builds)"
fi
