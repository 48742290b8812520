// The command line without DDS: help, usage errors and their exit codes (in-process).
#include "operator_station/monitor/monitor_cli.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace handpick::monitor {
namespace {

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

CliRun RunCli(std::vector<std::string> args) {
  args.insert(args.begin(), "handpick-monitor");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  CliRun run;
  run.code = RunMonitorProgram(static_cast<int>(argv.size()), argv.data());
  run.out = ::testing::internal::GetCapturedStdout();
  run.err = ::testing::internal::GetCapturedStderr();
  return run;
}

TEST(MonitorCli, HelpListsTheSubcommands) {
  const CliRun run = RunCli({"--help"});
  EXPECT_EQ(run.code, 0);
  for (const char* word : {"status", "echo", "stats", "--log-level", "--version"}) {
    EXPECT_NE(run.out.find(word), std::string::npos) << word << " in:\n" << run.out;
  }
}

TEST(MonitorCli, EachSubcommandHasHelpWithItsOptions) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"status", {"--once", "--timeout", "--robot-id", "--domain", "--dds-profile"}},
      {"echo", {"TOPIC", "--json", "--count", "joint_state", "--robot-id", "--domain"}},
      {"stats", {"--seconds", "--json", "--domain", "Latency"}}};
  for (const auto& [command, words] : expected) {
    const CliRun run = RunCli({command, "--help"});
    EXPECT_EQ(run.code, 0) << command;
    for (const std::string& word : words) {
      EXPECT_NE(run.out.find(word), std::string::npos) << word << " in:\n" << run.out;
    }
  }
}

TEST(MonitorCli, VersionPrintsTheProjectVersion) {
  const CliRun run = RunCli({"--version"});
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("handpick-monitor 0."), std::string::npos) << run.out;
}

TEST(MonitorCli, UnknownSubcommandIsAUsageError) {
  const CliRun run = RunCli({"bogus"});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("bogus"), std::string::npos) << run.err;
}

TEST(MonitorCli, MissingSubcommandIsAUsageError) {
  const CliRun run = RunCli({});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("a subcommand is required"), std::string::npos) << run.err;
}

TEST(MonitorCli, UnknownTopicListsTheTopics) {
  const CliRun run = RunCli({"echo", "joint_states"});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("unknown topic 'joint_states'"), std::string::npos) << run.err;
  for (const char* topic : {"target_pose", "gesture_event", "operator_command", "hand_frame",
                            "joint_state", "robot_status", "harvest_event", "fault"}) {
    EXPECT_NE(run.err.find(topic), std::string::npos) << topic << " in:\n" << run.err;
  }
}

TEST(MonitorCli, BadValuesAreUsageErrors) {
  EXPECT_EQ(RunCli({"echo", "fault", "--count", "0"}).code, 2);
  EXPECT_EQ(RunCli({"stats", "--seconds", "0"}).code, 2);
  EXPECT_EQ(RunCli({"status", "--timeout", "-1"}).code, 2);
  EXPECT_EQ(RunCli({"status", "--robot-id", "bad id!"}).code, 2);
  EXPECT_EQ(RunCli({"status", "--domain", "999"}).code, 2);
}

TEST(MonitorCli, PrintConfigNeedsNoSubcommand) {
  const CliRun run = RunCli({"--print-config"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("robot_id"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace handpick::monitor
