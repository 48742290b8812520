#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time on a scratch copy of its seed corpus (the repo's
# corpus is never modified) and fails on any crash, leak, timeout or sanitizer report.
#   run_fuzzer.sh [--replay] FUZZER CORPUS_DIR ARTIFACT_DIR   (HANDPICK_FUZZ_SECONDS, default 30)
# --replay runs every seed once instead (-runs=0). The outcome is recorded as a test result
# (tests/support/test_results.h) when HANDPICK_TEST_RESULTS is set.
set -euo pipefail
replay=0
if [[ ${1:-} == --replay ]]; then replay=1; shift; fi
fuzzer="$1"
corpus="$2"
artifacts="$3"
seconds="${HANDPICK_FUZZ_SECONDS:-30}"

work="$(mktemp -d "${TMPDIR:-/tmp}/handpick-fuzz.XXXXXX")"
trap 'rm -rf "${work}"' EXIT
mkdir -p "${work}/corpus" "${artifacts}"
cp -R "${corpus}/." "${work}/corpus/"

name="$(basename "${fuzzer}")"
budget=(-max_total_time="${seconds}")
if ((replay)); then
  name="${name}_replay"
  budget=(-runs=0)
fi
record() {
  [[ -n ${HANDPICK_TEST_RESULTS:-} ]] || return 0
  mkdir -p "${HANDPICK_TEST_RESULTS}"
  printf '%s\t%s\t%s\t%s\t\n' "${HANDPICK_TEST_LABEL:-fuzz}" "${name}" \
    "$( ((replay)) && echo "seed corpus" || echo "${seconds} s of fuzzing")" "$1" \
    >>"${HANDPICK_TEST_RESULTS}/${name}.tsv"
}
# -timeout: one input taking 10 s is a hang; -rss_limit_mb: memory growth is a failure too.
set +e
"${fuzzer}" "${budget[@]}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
  -artifact_prefix="${artifacts}/" "${work}/corpus" > "${work}/log" 2>&1
status=$?
set -e
# The summary: coverage reached and speed, from libFuzzer's last status line and final stats.
grep -E '^#[0-9]+[[:space:]]+DONE' "${work}/log" | tail -n 1 || true
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "${work}/log" || true
if [[ ${status} -ne 0 ]]; then
  tail -n 80 "${work}/log"
  echo "${name}: failed (exit ${status}); the input is in ${artifacts}/" >&2
  record failed
  exit 1
fi
record passed
if ((replay)); then
  echo "${name}: every seed ran without a crash, leak or sanitizer report"
else
  echo "${name}: ${seconds} s without a crash, leak or sanitizer report"
fi
