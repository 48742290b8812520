// The main of every GoogleTest program of the project (handpick_test links it instead of
// gtest_main). It records each test's outcome (tests/support/test_results.h) and turns a skip
// into something ctest can see: a program that skipped a test and failed none exits with
// kSkipExitCode, which handpick_test declares as the test's SKIP_RETURN_CODE, so ctest reports
// "Skipped" rather than "Passed", and the reasons are printed last.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/test_results.h"

namespace {

using handpick::testing::RecordTestResult;
using handpick::testing::TestOutcome;

class ResultRecorder : public ::testing::EmptyTestEventListener {
 public:
  explicit ResultRecorder(std::string program) : program_(std::move(program)) {}

  const std::vector<std::pair<std::string, std::string>>& skipped() const { return skipped_; }

 private:
  // A skip in SetUpTestSuite is reported once, outside any test: keep it for the tests it skips.
  void OnTestPartResult(const ::testing::TestPartResult& part) override {
    if (part.skipped()) last_skip_reason_ = part.message();
  }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    const std::string name = std::string(info.test_suite_name()) + "." + info.name();
    const auto* result = info.result();
    if (result->Failed()) {
      RecordTestResult(program_, name, TestOutcome::kFailed);
    } else if (result->Skipped()) {
      const std::string reason = SkipReason(*result);
      RecordTestResult(program_, name, TestOutcome::kSkipped, reason);
      skipped_.emplace_back(name, reason);
    } else {
      RecordTestResult(program_, name, TestOutcome::kPassed);
    }
  }

  std::string SkipReason(const ::testing::TestResult& result) const {
    for (int i = 0; i < result.total_part_count(); ++i) {
      const auto& part = result.GetTestPartResult(i);
      if (part.skipped() && *part.message() != '\0') return part.message();
    }
    return last_skip_reason_.empty() ? "skipped without a reason" : last_skip_reason_;
  }

  std::string program_;
  std::string last_skip_reason_;
  std::vector<std::pair<std::string, std::string>> skipped_;
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const std::string program = std::filesystem::path(argv[0]).filename().string();
  auto* recorder = new ResultRecorder(program);  // owned by gtest's listener list
  ::testing::UnitTest::GetInstance()->listeners().Append(recorder);
  const int status = RUN_ALL_TESTS();
  if (status != 0 || recorder->skipped().empty()) return status;
  std::printf("%s: %zu test(s) skipped:\n", program.c_str(), recorder->skipped().size());
  for (const auto& [name, reason] : recorder->skipped()) {
    std::printf("  %s: %s\n", name.c_str(), reason.c_str());
  }
  return handpick::testing::kSkipExitCode;
}
