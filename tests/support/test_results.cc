#include "tests/support/test_results.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace handpick::testing {
namespace {

const char* OutcomeName(TestOutcome outcome) {
  switch (outcome) {
    case TestOutcome::kPassed: return "passed";
    case TestOutcome::kFailed: return "failed";
    case TestOutcome::kSkipped: return "skipped";
  }
  return "failed";
}

// Tabs and line breaks would split the record; a reason is one line of prose.
std::string OneField(std::string_view text) {
  std::string field(text);
  for (char& c : field) {
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  }
  while (!field.empty() && field.back() == ' ') field.pop_back();
  return field;
}

}  // namespace

void RecordTestResult(std::string_view program, std::string_view test, TestOutcome outcome,
                      std::string_view reason) {
  const char* dir = std::getenv("HANDPICK_TEST_RESULTS");
  if (dir == nullptr || *dir == '\0') return;
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  const auto path = std::filesystem::path(dir) / (std::string(program) + ".tsv");
  FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr) {
    std::fprintf(stderr, "cannot append the test result to %s\n", path.c_str());
    return;
  }
  const char* label = std::getenv("HANDPICK_TEST_LABEL");
  std::fprintf(file, "%s\t%s\t%s\t%s\t%s\n", label ? label : "unlabelled",
               OneField(program).c_str(), OneField(test).c_str(), OutcomeName(outcome),
               OneField(reason).c_str());
  std::fclose(file);
}

}  // namespace handpick::testing
