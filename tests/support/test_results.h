// One line per test case in $HANDPICK_TEST_RESULTS/<program>.tsv (label, program, test,
// passed|failed|skipped, reason), so deploy/ci/test-summary.sh can say per kind what ran, what
// passed and what skipped and why. Written as each test ends, so a program that crashes later
// still leaves the lines of the tests it finished. Without the variable nothing is written.
#pragma once

#include <string_view>

namespace handpick::testing {

enum class TestOutcome { kPassed, kFailed, kSkipped };

// Appends one result line; `program` is the test program's name, `reason` why it skipped.
void RecordTestResult(std::string_view program, std::string_view test, TestOutcome outcome,
                      std::string_view reason = {});

// ctest's SKIP_RETURN_CODE: a program that skipped anything and failed nothing exits with it,
// so ctest shows it "Skipped" instead of "Passed".
inline constexpr int kSkipExitCode = 77;

}  // namespace handpick::testing
