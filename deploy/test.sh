#!/usr/bin/env bash
# The whole test suite from a fresh clone: install dependencies, build once with GCC and run
# every test kind except benchmarks (unit, integration, fault, security, browser); then build
# and install the Debian packages and run them from their installed paths; then the sanitizer
# job (clang-14 ASan+UBSan build of the tests labelled `sanitize`, and the bounded fuzz runs).
# Each part ends with one line per kind of test: ran, passed, skipped and why. With CI=true a
# skip fails the run: CI is meant to run everything.
#
# Extra arguments go to the first ctest run (e.g. -L unit). HANDPICK_PACKAGE_JOB=0 and
# HANDPICK_SANITIZE_JOB=0 skip those two jobs; HANDPICK_BENCHMARKS=1 also builds the benchmarks
# (CI does not run them, so it does not build them).
# Both builds go through ccache (deploy/ccache-env.sh); CCACHE_DISABLE=1 measures a cold run.
# The sanitizer build starts right after the install at idle priority (SCHED_IDLE), on what the
# GCC build leaves of the CPU, and is paused while the GCC tests run: even at idle priority a
# compiler beside them stalled the pty-timed serial tests and the DDS deadline test (measured in
# two fresh-root runs); it resumes beside the packaging.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
SECONDS=0
parts=()
# Records how long the part that just ended took, for the closing line.
part_done() {
  parts+=("$1 $((SECONDS - part_started)) s")
  echo "test.sh: $1 done at ${SECONDS} s${2:+ ($2)}"
  part_started=${SECONDS}
}
part_started=0

bash deploy/install-deps.sh
bash deploy/js-deps.sh
part_done install

source deploy/ccache-env.sh
ccache --zero-stats >/dev/null
sanitize_job=${HANDPICK_SANITIZE_JOB:-1}
if [[ ${sanitize_job} == 1 ]]; then
  mkdir -p build-asan
  idle=(chrt --idle 0)
  "${idle[@]}" true 2>/dev/null || idle=(nice -n 19)
  # Same session on purpose: a new one (setsid) is a new scheduler autogroup, which gets an
  # equal share of the CPU whatever its priority (measured: the GCC build took 19 instead of
  # 13 minutes). An early exit (a failed GCC build) stops the whole tree.
  "${idle[@]}" bash deploy/ci/sanitize.sh build >build-asan/sanitize-build.log 2>&1 &
  sanitize_build=$!
  # signal_tree SIGNAL PID: PID and all its descendants.
  signal_tree() {
    local child
    for child in $(pgrep -P "$2"); do signal_tree "$1" "${child}"; done
    kill "-$1" "$2" 2>/dev/null || true
  }
  trap 'signal_tree CONT "${sanitize_build}"; signal_tree TERM "${sanitize_build}"' EXIT
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHANDPICK_BUILD_TESTS=ON \
  -DHANDPICK_BUILD_BENCHMARKS="$([[ ${HANDPICK_BENCHMARKS:-0} == 1 ]] && echo ON || echo OFF)" \
  "${handpick_ccache_flags[@]}" >/dev/null
cmake --build build -j"$jobs"
part_done "GCC build" "$(cache_summary) so far, both builds"

status=0
bash deploy/ci/test-summary.sh --reset build
[[ ${sanitize_job} == 1 ]] && signal_tree STOP "${sanitize_build}"
# Twice the cores: the suite mostly waits (timers, links, child programs). Measured here:
# 60 CPU-s in 240 s at -j2, 44 CPU-s in 116 s at -j4.
ctest --test-dir build -LE bench --output-on-failure -j"$((2 * jobs))" "$@" || status=1
[[ ${sanitize_job} == 1 ]] && signal_tree CONT "${sanitize_build}"
bash deploy/ci/test-summary.sh build gcc || status=1
part_done tests

if [[ ${HANDPICK_PACKAGE_JOB:-1} == 1 ]]; then
  bash deploy/ci/package.sh build || status=1
  part_done packages
fi
if [[ ${sanitize_job} == 1 ]]; then
  # The build has been running beside the parts above; this part is only the wait for its rest.
  if wait "${sanitize_build}"; then
    grep '^sanitize.sh: build [0-9]' build-asan/sanitize-build.log
    part_done "sanitizer build (rest)" "$(cache_summary), both builds"
    HANDPICK_FUZZ_SECONDS=${HANDPICK_FUZZ_SECONDS:-15} bash deploy/ci/sanitize.sh test || status=1
    part_done "sanitizer tests"
  else
    echo "test.sh: the sanitizer build failed; the end of build-asan/sanitize-build.log:" >&2
    tail -n 80 build-asan/sanitize-build.log >&2
    status=1
  fi
fi
echo "test.sh: $( ((status == 0)) && echo passed || echo FAILED) in ${SECONDS} s:" \
     "$(IFS=,; echo "${parts[*]}" | sed 's/,/, /g') (load $(cut -d' ' -f1-3 /proc/loadavg))"
exit "${status}"
