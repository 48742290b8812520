// The shown outputs of a whole session in the user documentation (<!-- output-of: docs-check:
// NAME -->, see docs_pages.h) are what the programs print today: the scenarios below run the
// real robot_server, handpick-monitor and operator_station on a test domain, as the demo does.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tests/packaging/docs_pages.h"
#include "tests/support/dds_test_env.h"

namespace {

using handpick::testing::SourceDir;

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += " '" + word + "'";
  return text;
}

// deploy/run-demo.sh's session with one fruit and no camera or console: the station's summary
// and JSON line, then what the status view printed.
std::string OneFruitSession() {
  std::string script = R"(work=$(mktemp -d) || exit 1
robot_server DDS --log-level warn --state-dir "$work" 2>"$work/robot.log" &
robot=$!
handpick-monitor status DDS >"$work/status.txt" 2>/dev/null &
monitor=$!
STATE_DIRECTORY="$work/station" operator_station DDS --source scripted --fruits 1 \
  --auto-start --exit-when-done --json --log-level warn --console-port 0
code=$?
kill $robot $monitor; wait
cat "$work/status.txt"; rm -rf "$work"
exit $code
)";
  const std::string dds = Joined(handpick::testing::LoopbackArgs(handpick::testing::TestDomain(0)));
  for (auto at = script.find(" DDS "); at != std::string::npos; at = script.find(" DDS ")) {
    script.replace(at, 5, dds + " ");
  }
  return script;
}

const std::map<std::string, std::string (*)()> kScenarios = {
    {"docs-check: one-fruit-session", OneFruitSession},
};

TEST(DocsSessionOutputTest, ShownSessionOutputsAreWhatTheProgramsPrint) {
  handpick::testing::PutInstalledProgramsOnPath();
  std::map<std::string, std::string> printed_by_scenario;
  int checked = 0;
  for (const auto& page : handpick::testing::ReadDocPages(SourceDir())) {
    for (const auto& shown : handpick::testing::ShownOutputs(page.text)) {
      if (shown.command.rfind("docs-check:", 0) != 0) continue;
      const std::string where = handpick::testing::Where(page, shown);
      const auto scenario = kScenarios.find(shown.command);
      if (scenario == kScenarios.end()) {
        ADD_FAILURE() << where << ": no such scenario in " << __FILE__;
        continue;
      }
      ++checked;
      if (!printed_by_scenario.count(shown.command)) {
        printed_by_scenario[shown.command] =
            handpick::testing::RunShell(scenario->second(), SourceDir(), 120);
      }
      const std::string& printed = printed_by_scenario[shown.command];
      for (const std::string& mismatch : handpick::testing::ShapeMismatches(shown.lines, printed)) {
        ADD_FAILURE() << where << ": " << mismatch << "\nprinted:\n" << printed;
      }
    }
  }
  EXPECT_GT(checked, 0) << "no docs-check: markers in the pages, or the marker reader is broken";
}

}  // namespace
