#!/usr/bin/env bash
# After a ctest run: one line per kind of test (ctest label) with how many tests ran, passed,
# failed and skipped, then every skip with its reason. Reads the results the test programs
# record in BUILD_DIR/test-results/ (tests/support/test_results.h).
#
#   deploy/ci/test-summary.sh --reset BUILD_DIR    before ctest: forget the last run's results
#   deploy/ci/test-summary.sh BUILD_DIR [NAME]     NAME titles the lines (default: tests)
#
# Exit status: 1 if a test failed; with CI=true also 1 if anything skipped, since CI is meant to
# run every test (each skip line says what is missing and how to get it); otherwise 0.
set -euo pipefail
# ctest keeps LastTestsFailed.log after a run that passed, so a caller clears it beforehand.
if [[ ${1:-} == --reset ]]; then
  rm -rf "${2:?usage: test-summary.sh --reset BUILD_DIR}/test-results" \
         "$2/Testing/Temporary/LastTestsFailed.log"
  exit 0
fi
build="${1:?usage: test-summary.sh BUILD_DIR [NAME]}"
title="${2:-tests}"
results="${build}/test-results"

shopt -s nullglob
files=("${results}"/*.tsv)
if ((${#files[@]} == 0)); then
  echo "${title}: no test recorded a result in ${results}: did ctest run any test?" >&2
  exit 1
fi

# Columns: label, program, test, outcome, reason. Plain awk (mawk on a clean Debian 12).
all="$(cat "${files[@]}")"
for label in $(cut -f1 <<<"${all}" | sort -u); do
  awk -F'\t' -v label="${label}" -v title="${title}" '$1 == label {
      n[$4]++; if ($4 != "skipped") ran++ }
    END { printf "%s: %-12s %5d ran, %5d passed, %d failed, %d skipped\n", title, label ":",
                 ran, n["passed"], n["failed"], n["skipped"] }' <<<"${all}"
done
# Each program's skips once per reason, and every failed test.
awk -F'\t' -v title="${title}" '$4 == "skipped" {
    key = $1 "\t" $2 "\t" $5; if (!(key in n)) order[++k] = key; n[key]++ }
  $4 == "failed" { printf "%s: FAILED: %s %s\n", title, $2, $3 }
  END { for (i = 1; i <= k; i++) { split(order[i], part, "\t")
          printf "%s: SKIPPED %s %s, %d test(s): %s\n", title, part[1], part[2], n[order[i]],
                 part[3] } }' <<<"${all}"

# A program that crashed or timed out before finishing a test recorded nothing: ctest knows.
failed_log="${build}/Testing/Temporary/LastTestsFailed.log"
status=0
if [[ -s ${failed_log} ]]; then
  echo "${title}: ctest failures: $(cut -d: -f2 "${failed_log}" | tr '\n' ' ')"
  status=1
fi
if cut -f4 "${files[@]}" | grep -qx failed; then status=1; fi
if [[ ${CI:-} == true ]] && cut -f4 "${files[@]}" | grep -qx skipped; then
  echo "${title}: FAILED: CI is meant to run every test, and the tests above skipped;" \
       "install what each SKIPPED line names (deploy/install-deps.sh, deploy/js-deps.sh, run" \
       "as root, the recordings in ../shared/data/leap)" >&2
  status=1
fi
exit "${status}"
