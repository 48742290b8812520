// The files the Debian packages install besides programs agree with each other and with the
// programs: the /etc/handpick site configs load and validate, the robot's servo device is the
// udev rule's symlink, and each systemd unit starts an installed program with its site config.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "shared/app/env_file.h"
#include "shared/config/config_loader.h"

namespace {

namespace fs = std::filesystem;

fs::path SourceDir() {
  const char* dir = std::getenv("HANDPICK_SOURCE_DIR");
  return dir == nullptr ? fs::path(".") : fs::path(dir);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first capture group of `pattern` in `text`, or "" when it does not match.
std::string Capture(const std::string& text, const std::string& pattern) {
  std::smatch match;
  return std::regex_search(text, match, std::regex(pattern)) ? match[1].str() : std::string();
}

// Each /etc/default file reads as `--env-file` reads it (a terminal run takes the service's
// settings) and sets the DDS profile, peer and domain the hardware guide names.
TEST(SiteFilesTest, EveryDefaultFileReadsAsAnEnvFileWithTheDdsSettings) {
  for (const char* name : {"handpick-robot", "handpick-operator", "handpick-camera"}) {
    std::set<std::string> variables;
    for (const auto& setting :
         handpick::app::ReadEnvFile(SourceDir() / "deploy/packaging/default" / name)) {
      variables.insert(setting.name);
    }
    for (const char* variable :
         {"HANDPICK_DDS_PROFILE", "HANDPICK_DDS_PEER", "HANDPICK_DDS_DOMAIN"}) {
      EXPECT_EQ(variables.count(variable), 1u) << name << " does not set " << variable;
    }
  }
}

TEST(SiteFilesTest, RobotSiteConfigLoadsAndKeepsTheSimulatedBus) {
  const auto config =
      handpick::config::LoadRobotConfig(SourceDir() / "deploy/packaging/etc/handpick/robot.pbtxt");
  // A freshly installed package must not drive servos before calibration.
  EXPECT_EQ(config.servo_bus().backend(), "sim");
  EXPECT_EQ(config.servo_bus().device(), "/dev/handpick-dxl");
}

TEST(SiteFilesTest, CameraSiteConfigLoads) {
  EXPECT_NO_THROW(handpick::config::LoadCameraConfig(SourceDir() /
                                                     "deploy/packaging/etc/handpick/camera.pbtxt"));
}

TEST(SiteFilesTest, OperatorSiteConfigLoads) {
  EXPECT_NO_THROW(handpick::config::LoadOperatorConfig(
      SourceDir() / "deploy/packaging/etc/handpick/operator.pbtxt"));
}

TEST(SiteFilesTest, UdevRuleLinksTheDeviceTheRobotConfigNames) {
  const std::string rule = ReadFile(SourceDir() / "deploy/udev/99-handpick-dynamixel.rules");
  const std::string link = Capture(rule, R"(SYMLINK\+="([^"]+)\")");
  const auto config =
      handpick::config::LoadRobotConfig(SourceDir() / "deploy/packaging/etc/handpick/robot.pbtxt");
  EXPECT_EQ("/dev/" + link, config.servo_bus().device());
  EXPECT_NE(rule.find(R"(ATTR{latency_timer}="1")"), std::string::npos);
  EXPECT_NE(rule.find(R"(SUBSYSTEM=="usb-serial")"), std::string::npos);
}

// ExecStart of `unit` runs /usr/bin/`program` with --config /etc/handpick/`config`.
void ExpectUnitStarts(const std::string& unit, const std::string& program,
                      const std::string& config) {
  const std::string text = ReadFile(SourceDir() / "deploy/systemd" / unit);
  ASSERT_FALSE(text.empty()) << unit;
  EXPECT_EQ(Capture(text, R"(\nExecStart=(\S+))"), "/usr/bin/" + program) << unit;
  EXPECT_EQ(Capture(text, R"(\nExecStart=.*--config (\S+))"), "/etc/handpick/" + config) << unit;
  EXPECT_TRUE(fs::exists(SourceDir() / "deploy/packaging/etc/handpick" / config)) << config;
  EXPECT_NE(text.find("\nRestart=on-failure"), std::string::npos) << unit;
}

TEST(SiteFilesTest, UnitsStartTheInstalledProgramsWithTheirSiteConfig) {
  ExpectUnitStarts("handpick-robot.service", "robot_server", "robot.pbtxt");
  ExpectUnitStarts("handpick-operator.service", "operator_station", "operator.pbtxt");
}

// The control programs ask for the real-time class, and the unit's limit lets the unprivileged
// user have that priority (without it they warn and run in the ordinary class).
TEST(SiteFilesTest, ControlUnitsRunTheControlPathInTheRealtimeClassTheyAreAllowed) {
  for (const char* unit : {"handpick-robot.service", "handpick-operator.service"}) {
    const std::string text = ReadFile(SourceDir() / "deploy/systemd" / unit);
    const std::string asked = Capture(text, R"(\nExecStart=.*--realtime-priority (\d+))");
    EXPECT_FALSE(asked.empty()) << unit;
    EXPECT_EQ(Capture(text, R"(\nLimitRTPRIO=(\d+))"), asked) << unit;
  }
}

TEST(SiteFilesTest, RobotUnitRunsAsTheDialoutSystemUser) {
  const std::string text = ReadFile(SourceDir() / "deploy/systemd/handpick-robot.service");
  EXPECT_EQ(Capture(text, R"(\nUser=(\S+))"), "handpick");
  EXPECT_EQ(Capture(text, R"(\nSupplementaryGroups=(\S+))"), "dialout");
  const std::string postinst = ReadFile(SourceDir() / "deploy/packaging/maintainer/postinst.in");
  EXPECT_NE(postinst.find("--groups dialout"), std::string::npos);
}

}  // namespace
