#include "shared/dds/dds_flags.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <vector>

namespace handpick::dds {
namespace {

using ::testing::HasSubstr;

std::string LoopbackProfile() {
  return std::string(std::getenv("HANDPICK_SOURCE_DIR")) + "/deploy/dds/loopback.xml";
}

class DdsFlagsTest : public ::testing::Test {
 protected:
  void Parse(std::vector<std::string> args) {
    std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
    app_.parse(args);
  }
  CLI::App app_{"test"};
  DdsFlags flags_;
  void SetUp() override { AddDdsFlags(app_, flags_); }
};

TEST_F(DdsFlagsTest, DefaultsNeedNoProfile) {
  Parse({});
  EXPECT_EQ(flags_.domain_id, 0u);
  EXPECT_EQ(flags_.robot_id, "arm1");
  EXPECT_EQ(ToParticipantOptions(flags_).config, "");
}

TEST_F(DdsFlagsTest, ProfileAndPeersBecomeOneCycloneConfig) {
  Parse({"--domain", "42", "--dds-profile", LoopbackProfile(), "--dds-peer", "192.0.2.7",
         "--dds-peer", "robot.local", "--robot-id", "arm-2"});
  EXPECT_EQ(flags_.robot_id, "arm-2");
  const ParticipantOptions options = ToParticipantOptions(flags_);
  EXPECT_EQ(options.domain_id, 42u);
  EXPECT_THAT(options.config, ::testing::StartsWith("file://" + LoopbackProfile() + ","));
  EXPECT_THAT(options.config, HasSubstr("<Peer address=\"192.0.2.7\"/>"));
  EXPECT_THAT(options.config, HasSubstr("<Peer address=\"robot.local\"/>"));
}

TEST_F(DdsFlagsTest, RejectsDomainBeyondCyclonePortRange) {
  EXPECT_THROW(Parse({"--domain", "233"}), CLI::ValidationError);
}

TEST_F(DdsFlagsTest, RejectsMissingProfileFile) {
  EXPECT_THROW(Parse({"--dds-profile", "/nonexistent/profile.xml"}), CLI::ValidationError);
}

TEST_F(DdsFlagsTest, RejectsPeerThatWouldBreakTheXml) {
  EXPECT_THROW(Parse({"--dds-peer", "a\"/><x"}), CLI::ValidationError);
}

TEST_F(DdsFlagsTest, RejectsBadRobotIds) {
  EXPECT_THROW(Parse({"--robot-id", "arm 1"}), CLI::ValidationError);
}

TEST(ValidateRobotIdTest, ExplainsWhatIsWrong) {
  EXPECT_EQ(ValidateRobotId("orchard_3-left"), "");
  EXPECT_THAT(ValidateRobotId(""), HasSubstr("1 to 31 characters"));
  EXPECT_THAT(ValidateRobotId(std::string(32, 'a')), HasSubstr("1 to 31 characters"));
  EXPECT_THAT(ValidateRobotId("arm/1"), HasSubstr("letters, digits"));
}

}  // namespace
}  // namespace handpick::dds
