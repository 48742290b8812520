#!/usr/bin/env bash
# Sanitizer CI job: builds with clang-14, AddressSanitizer + UndefinedBehaviorSanitizer and the
# libFuzzer targets (build-asan) the tests labelled `sanitize` (handpick_test(... SANITIZE):
# parsers, state machines, the DDS layer, the control loop and the servo driver, where memory
# and undefined-behaviour bugs hide; the console, Foxglove and whole-system tests run in the
# GCC job only), runs them, then every fuzz target for a bounded time. Any sanitizer report,
# crash or leak fails the job.
#
#   deploy/ci/sanitize.sh               # everything
#   deploy/ci/sanitize.sh build         # only configure and build (deploy/test.sh runs this
#                                       # early, at idle priority, beside the GCC job)
#   deploy/ci/sanitize.sh test          # only run the tests and fuzz targets of a built tree
#   HANDPICK_FUZZ_SECONDS=10 deploy/ci/sanitize.sh   # shorter fuzz runs
#
# Environment: BUILD_DIR (default <repo>/build-asan), JOBS (default: nproc),
# HANDPICK_FUZZ_SECONDS (per fuzz target, default 30).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${BUILD_DIR:-${repo}/build-asan}"
jobs="${JOBS:-$(nproc)}"
fuzz_seconds="${HANDPICK_FUZZ_SECONDS:-30}"
phase="${1:-all}"
case "${phase}" in
  all | build | test) ;;
  *) echo "sanitize.sh: unknown phase '${phase}'; use build, test or nothing (both)" >&2; exit 2 ;;
esac
start=$(date +%s)

build_tree() {
  launcher=()
  if command -v ccache >/dev/null; then
    source "${repo}/deploy/ccache-env.sh"
    launcher=("${handpick_ccache_flags[@]}")
  fi

  # -O1 with line tables keeps stack traces readable and the build quick; asserts stay on
  # (no NDEBUG).
  cmake -S "${repo}" -B "${build}" -G Ninja \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DHANDPICK_SANITIZE=ON -DHANDPICK_FUZZ=ON "${launcher[@]}"
  # Only what the sanitized tests need (their targets pull in the programs they start).
  mapfile -t targets < <(ctest --test-dir "${build}" -N -L 'sanitize|fuzz' |
    sed -n 's/^ *Test *#[0-9]*: \([A-Za-z0-9_-]*\)$/\1/p' | sed 's/_replay$//' | sort -u)
  ((${#targets[@]} > 0)) || { echo "sanitize.sh: no test targets found in ${build}" >&2; exit 1; }
  echo "sanitize.sh: building ${#targets[@]} test targets"
  cmake --build "${build}" -j"${jobs}" --target "${targets[@]}"
  echo "sanitize.sh: build $(($(date +%s) - start)) s"
}

run_tests() {
  local tested_from
  tested_from=$(date +%s)

  # Every sanitizer report is fatal and printed with its stack. Leak detection is on with no
  # suppressions: nothing in the tree or its libraries has needed one.
  export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export HANDPICK_FUZZ_SECONDS="${fuzz_seconds}"

  bash "${repo}/deploy/ci/test-summary.sh" --reset "${build}"
  local status=0
  ctest --test-dir "${build}" -L sanitize --output-on-failure -j"${jobs}" || status=1
  tested=$(date +%s)
  ctest --test-dir "${build}" -L fuzz --output-on-failure -j"${jobs}" || status=1
  done_at=$(date +%s)
  bash "${repo}/deploy/ci/test-summary.sh" "${build}" "asan+ubsan" || status=1

  echo "sanitize.sh: sanitize tests $((tested - tested_from)) s, fuzz $((done_at - tested)) s" \
       "(load: $(cut -d' ' -f1-3 /proc/loadavg))"
  return "${status}"
}

# Plain ifs: errexit would not apply inside a function called from a || list.
if [[ ${phase} != test ]]; then build_tree; fi
if [[ ${phase} != build ]]; then run_tests; fi
