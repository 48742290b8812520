// The command-line conventions of issue 7, checked on every program handpick installs (the
// HANDPICK_PROGRAMS list of handpick_program): --help and --version exit 0 on stdout with
// nothing on stderr; --help lists --config, --env-file, --print-config, --log-level, --version and
// documents the exit codes; programs that talk DDS list --domain; --print-config prints the
// effective configuration on stdout; a usage error exits 2 with its reason on stderr. Known gaps
// are listed below with their owner; a listed gap that gets fixed fails the test too, so the list
// stays true.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/built_program.h"
#include "tests/support/process_run.h"

namespace {

using handpick::testing::ProcessResult;

struct Program {
  std::string name;
  std::string path_in_build_tree;
};

// --help, --version and --print-config answer at once; a minute means the program hangs.
ProcessResult RunToCompletion(const Program& program, const std::vector<std::string>& args) {
  return handpick::testing::RunProcess(handpick::testing::BuiltProgram(program.path_in_build_tree),
                                       args, std::chrono::minutes(1));
}

const std::vector<Program> kPrograms = {
#include "installed_programs.inc"
};

// Programs that join a DDS domain, with the subcommands whose --help must list --domain.
const std::vector<std::pair<std::string, std::vector<std::string>>> kDdsPrograms = {
    {"robot_server", {}},
    {"operator_station", {}},
    {"handpick-monitor", {"status", "echo", "stats"}},
    {"handpick-camera", {}},
};

enum class Convention { kExitCodesInHelp, kPrintConfigAlone };

// Gaps found by this test, reported to their owners; remove an entry when it is fixed.
const std::set<std::pair<std::string, Convention>> kKnownGaps = {};

// One usage error per program and a word its message must hold; programs not listed get a bad
// --log-level. Each must exit 2 with the message on stderr, before doing any work.
const std::map<std::string, std::pair<std::vector<std::string>, std::string>> kUsageErrors = {
    {"robot_server", {{"--dds-identity", "robot"}, "needs --dds-security"}},
    {"operator_station", {{"--dds-security", "/tmp"}, "needs --dds-identity"}},
    {"handpick-monitor", {{"status", "--dds-security", "/tmp"}, "needs --dds-identity"}},
    {"handpick-camera", {{"--dds-identity", "robot"}, "needs --dds-security"}},
    {"handpick-hand", {{"/nonexistent/take.ndjson.gz"}, "/nonexistent/take.ndjson.gz"}},
    {"handpick-hand-eval", {{"--data-dir", "/nonexistent"}, "/nonexistent"}},
    {"handpick-dxl", {{"read", "1"}, "ITEM"}},
    {"handpick-virtual-bus", {{"--baud", "fast"}, "--baud"}},
};

// Writes `text` to a file named `name` in the test's temporary folder; returns its path.
std::string WriteTempFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path.string();
}

const Program& ProgramNamed(const std::string& name) {
  const auto found = std::find_if(kPrograms.begin(), kPrograms.end(),
                                  [&](const Program& p) { return p.name == name; });
  if (found == kPrograms.end()) throw std::runtime_error(name + " is not in HANDPICK_PROGRAMS");
  return *found;
}

bool Contains(const std::string& text, const std::string& word) {
  return text.find(word) != std::string::npos;
}

// Checks one convention: holds unless listed as a gap; a listed gap must still be a gap.
void ExpectConvention(const Program& p, Convention c, bool holds, const std::string& what) {
  const bool known_gap = kKnownGaps.count({p.name, c}) > 0;
  if (known_gap) {
    EXPECT_FALSE(holds) << p.name << " now " << what
                        << ": remove it from kKnownGaps in tests/packaging/";
  } else {
    EXPECT_TRUE(holds) << p.name << " does not " << what;
  }
}

class ProgramConventionsTest : public ::testing::TestWithParam<Program> {};

TEST_P(ProgramConventionsTest, HelpExitsZeroOnStdoutWithTheCommonFlags) {
  const Program& p = GetParam();
  const ProcessResult help = RunToCompletion(p, {"--help"});
  ASSERT_EQ(help.exit_code, 0) << p.name << " --help\n" << help.err;
  EXPECT_EQ(help.err, "") << p.name << " --help writes to stderr";
  for (const char* flag :
       {"--config", "--env-file", "--print-config", "--log-level", "--version"}) {
    EXPECT_TRUE(Contains(help.out, flag)) << p.name << " --help does not list " << flag;
  }
  // The codes of README "Exit codes (every program)"; 3 is handpick-kinematics' alone.
  const bool exit_codes = Contains(help.out, "Exit codes:") &&
                          Contains(help.out, "\n  1  the work failed at run time") &&
                          Contains(help.out, "\n  2  bad command line or invalid configuration") &&
                          Contains(help.out, "\n  3  ") == (p.name == "handpick-kinematics");
  ExpectConvention(p, Convention::kExitCodesInHelp, exit_codes,
                   "document its exit codes (\"Exit codes:\" 1, 2 and only its own 3) in --help");
}

TEST_P(ProgramConventionsTest, VersionPrintsNameAndProjectVersionOnStdout) {
  const Program& p = GetParam();
  const ProcessResult version = RunToCompletion(p, {"--version"});
  EXPECT_EQ(version.exit_code, 0) << version.err;
  EXPECT_EQ(version.out, p.name + " " + HANDPICK_VERSION + "\n");
  EXPECT_EQ(version.err, "");
}

TEST_P(ProgramConventionsTest, PrintConfigAlonePrintsTheConfigurationOnStdout) {
  const Program& p = GetParam();
  const ProcessResult config = RunToCompletion(p, {"--print-config"});
  const bool holds = config.exit_code == 0 && Contains(config.out, "robot_id:") && config.err == "";
  ExpectConvention(p, Convention::kPrintConfigAlone, holds,
                   "print its configuration for `--print-config` alone (exit 0, stdout only)");
}

TEST_P(ProgramConventionsTest, UsageErrorExitsTwoWithTheReasonOnStderr) {
  const Program& p = GetParam();
  const auto listed = kUsageErrors.find(p.name);
  const auto [args, reason] = listed != kUsageErrors.end()
                                  ? listed->second
                                  : std::pair<std::vector<std::string>, std::string>{
                                        {"--log-level", "loud"}, "unknown log level 'loud'"};
  const ProcessResult run = RunToCompletion(p, args);
  EXPECT_EQ(run.exit_code, 2) << p.name << " " << args.front() << "\n" << run.err;
  EXPECT_TRUE(Contains(run.err, reason)) << p.name << " stderr:\n" << run.err;
}

// --env-file is read before anything else: a bad line is a usage error naming file and line.
TEST_P(ProgramConventionsTest, ABadEnvFileLineExitsTwoNamingTheFileAndLine) {
  const Program& p = GetParam();
  const std::string file = WriteTempFile(
      p.name + ".env", "# site settings\nHANDPICK_DDS_DOMAIN=5\nexport HANDPICK_DDS_PEER=robot\n");
  const ProcessResult run = RunToCompletion(p, {"--env-file", file});
  EXPECT_EQ(run.exit_code, 2) << p.name << "\n" << run.err;
  EXPECT_TRUE(Contains(run.err, file + ":3: 'export HANDPICK_DDS_PEER' is not a variable name"))
      << p.name << " stderr:\n"
      << run.err;
}

TEST_P(ProgramConventionsTest, UnknownOptionSuggestsTheNearestOne) {
  const Program& p = GetParam();
  const ProcessResult run = RunToCompletion(p, {"--log-levle", "debug"});
  EXPECT_EQ(run.exit_code, 2) << p.name << "\n" << run.err;
  EXPECT_TRUE(Contains(run.err, "unknown option --log-levle; did you mean --log-level?"))
      << p.name << " stderr:\n"
      << run.err;
}

// A subcommand's options count as near names too, before or after the subcommand.
TEST(ProgramConventionsSuggestionTest, SubcommandOptionsAreSuggested) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"status", "--domian", "5"},
                                                                {"--domian", "5", "status"}}) {
    const ProcessResult run = RunToCompletion(ProgramNamed("handpick-monitor"), args);
    EXPECT_EQ(run.exit_code, 2) << args.front() << "\n" << run.err;
    EXPECT_TRUE(Contains(run.err, "unknown option --domian; did you mean --domain?"))
        << args.front() << "\n"
        << run.err;
  }
}

// A subcommand's options are taken before it as well as after it: each order of `before`
// (ahead of the subcommand) and `after` must do the same, which `shows` (on stdout or stderr)
// proves. No hardware or robot is there, so the runs fail at run time (exit 1), never with 2.
struct BothOrders {
  std::string program;
  std::string subcommand;
  std::vector<std::string> before;
  std::vector<std::string> after;
  std::string shows;
};
const std::vector<BothOrders> kBothOrders = {
    {"handpick-monitor",
     "status",
     {"--domain", "229"},
     {"--once", "--timeout", "0.2"},
     "no robot on domain 229"},
    {"handpick-dxl",
     "scan",
     {"--ids", "3-4", "--yes"},
     {"--device", "/nonexistent/tty"},
     "scanning /nonexistent/tty at 1000000 bit/s, Protocol 1.0, ids 3-4"},
};

TEST(ProgramConventionsOrderTest, SubcommandOptionsWorkBeforeOrAfterTheSubcommand) {
  for (const BothOrders& c : kBothOrders) {
    std::vector<std::string> ahead = c.before;
    ahead.push_back(c.subcommand);
    ahead.insert(ahead.end(), c.after.begin(), c.after.end());
    std::vector<std::string> behind = {c.subcommand};
    behind.insert(behind.end(), c.before.begin(), c.before.end());
    behind.insert(behind.end(), c.after.begin(), c.after.end());
    for (const auto& args : {ahead, behind}) {
      const ProcessResult run = RunToCompletion(ProgramNamed(c.program), args);
      EXPECT_EQ(run.exit_code, 1) << c.program << " " << args.front() << "\n" << run.err;
      EXPECT_TRUE(Contains(run.out + run.err, c.shows)) << c.program << " " << args.front() << "\n"
                                                        << run.out << run.err;
    }
  }
}

// operator_station --auto-start --duration: the duration also ends the wait for a robot, a hint
// says what to check every 5 s meanwhile, and --exit-when-done exits 1 as nothing was done.
TEST(ProgramConventionsStationTest, TheDurationBoundsTheWaitForARobotWithAHintMeanwhile) {
  const ProcessResult run = RunToCompletion(ProgramNamed("operator_station"),
                                            {"--domain", "228", "--auto-start", "--exit-when-done",
                                             "--duration", "6", "--console-port", "0"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_TRUE(Contains(run.err, "no robot 'arm1' on domain 228 yet: is robot_server running"))
      << run.err;
  EXPECT_TRUE(Contains(run.err, "--duration ended waiting 6 s for the robot")) << run.err;
}

// A terminal run with the service's environment file: its variables are the flags' defaults,
// the command line wins, the file wins over the inherited environment, and the log says
// where each value came from. No robot is there: each run ends at once with exit 1.
TEST(ProgramConventionsEnvFileTest, TheFileGivesTheDefaultsTheCommandLineWins) {
  const Program& monitor = ProgramNamed("handpick-monitor");
  const std::string file = WriteTempFile("handpick-operator.env", "HANDPICK_DDS_DOMAIN=227\n");
  const std::vector<std::string> once = {"--once", "--timeout", "0.2"};
  auto run_status = [&](std::vector<std::string> args) {
    args.insert(args.end(), once.begin(), once.end());
    const ProcessResult run = RunToCompletion(monitor, args);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    return run.err;
  };
  std::string err = run_status({"--env-file", file, "status"});
  EXPECT_TRUE(Contains(err, "no robot on domain 227")) << err;
  EXPECT_TRUE(Contains(err, "--domain 227 from HANDPICK_DDS_DOMAIN (" + file + ":1)")) << err;

  err = run_status({"--env-file", file, "status", "--domain", "226"});
  EXPECT_TRUE(Contains(err, "no robot on domain 226")) << err;
  EXPECT_TRUE(Contains(
      err, "--domain 226 from the command line, over HANDPICK_DDS_DOMAIN=227 (" + file + ":1)"))
      << err;

  setenv("HANDPICK_DDS_DOMAIN", "225", 1);  // inherited by the runs below
  err = run_status({"--env-file", file, "status"});
  EXPECT_TRUE(Contains(err, "no robot on domain 227")) << err;
  EXPECT_TRUE(Contains(err, "(" + file + ":1, over the environment's 225)")) << err;
  // A flag given to one subcommand is not overwritten by the variable read for the others.
  err = run_status({"status", "--domain", "226"});
  EXPECT_TRUE(Contains(err, "no robot on domain 226")) << err;
  unsetenv("HANDPICK_DDS_DOMAIN");
}

// The programs of kDdsPrograms.
class DdsProgramConventionsTest : public ::testing::TestWithParam<Program> {};

TEST_P(DdsProgramConventionsTest, TakesDomain) {
  const Program& p = GetParam();
  const auto dds = std::find_if(kDdsPrograms.begin(), kDdsPrograms.end(),
                                [&](const auto& entry) { return entry.first == p.name; });
  ASSERT_NE(dds, kDdsPrograms.end());
  std::vector<std::vector<std::string>> invocations;
  if (dds->second.empty()) invocations.push_back({"--help"});
  for (const std::string& sub : dds->second) invocations.push_back({sub, "--help"});
  for (const auto& args : invocations) {
    const ProcessResult help = RunToCompletion(p, args);
    EXPECT_EQ(help.exit_code, 0) << p.name << " " << args.front();
    EXPECT_TRUE(Contains(help.out, "--domain")) << p.name << " " << args.front() << " --help";
  }
}

TEST(ProgramConventionsListTest, EveryKnownProgramIsChecked) {
  std::set<std::string> names;
  for (const Program& p : kPrograms) names.insert(p.name);
  for (const char* expected : {"robot_server", "operator_station", "handpick-monitor",
                               "handpick-dxl", "handpick-kinematics"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected << " is not in HANDPICK_PROGRAMS";
  }
  for (const auto& [name, convention] : kKnownGaps) {
    EXPECT_EQ(names.count(name), 1u) << "kKnownGaps names " << name << ", not a program";
  }
  for (const auto& [name, usage_error] : kUsageErrors) {
    EXPECT_EQ(names.count(name), 1u) << "kUsageErrors names " << name << ", not a program";
  }
  for (const auto& [name, subcommands] : kDdsPrograms) {
    EXPECT_EQ(names.count(name), 1u) << "kDdsPrograms names " << name << ", not a program";
  }
}

std::string ProgramName(const ::testing::TestParamInfo<Program>& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

std::vector<Program> DdsPrograms() {
  std::vector<Program> programs;
  for (const Program& p : kPrograms) {
    for (const auto& entry : kDdsPrograms) {
      if (entry.first == p.name) programs.push_back(p);
    }
  }
  return programs;
}

INSTANTIATE_TEST_SUITE_P(Installed, ProgramConventionsTest, ::testing::ValuesIn(kPrograms),
                         ProgramName);
INSTANTIATE_TEST_SUITE_P(Installed, DdsProgramConventionsTest, ::testing::ValuesIn(DdsPrograms()),
                         ProgramName);

}  // namespace
