#include "shared/dds/wire_version.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shared/dds/status.h"

namespace handpick::dds {
namespace {

using ::testing::HasSubstr;

TEST(WireVersionTest, MatchesOnlyTheSameVersion) {
  EXPECT_EQ(CheckWireVersion(kWireVersion), WireCheck::kMatch);
  EXPECT_EQ(CheckWireVersion(kWireVersion - 1), WireCheck::kPeerOlder);
  EXPECT_EQ(CheckWireVersion(kWireVersion + 1), WireCheck::kPeerNewer);
  EXPECT_EQ(CheckWireVersion(0u), WireCheck::kPeerOlder);  // an unstamped sample
}

TEST(WireVersionTest, MakeSampleStampsVersionAndRobot) {
  const auto pose = MakeSample<handpick_TargetPose>("arm7");
  EXPECT_EQ(pose.wire_version, kWireVersion);
  EXPECT_EQ(TextOf(pose.robot_id), "arm7");
  EXPECT_EQ(pose.seq, 0u);
  EXPECT_EQ(CheckWireVersion(pose), WireCheck::kMatch);
}

TEST(WireVersionTest, MismatchMessageNamesTopicRobotVersionsAndRemedy) {
  auto status = MakeSample<handpick_RobotStatus>("arm1");
  status.wire_version = kWireVersion + 1;
  const std::string text = DescribeWireMismatch(status);
  EXPECT_THAT(text, HasSubstr("handpick_robot_status"));
  EXPECT_THAT(text, HasSubstr("'arm1'"));
  EXPECT_THAT(text, HasSubstr("wire version " + std::to_string(kWireVersion + 1)));
  EXPECT_THAT(text, HasSubstr("update this program"));
  EXPECT_EQ(DescribeWireMismatch(kWireVersion, "t", "r"), "");
}

TEST(TextFieldTest, SetTextTerminatesAndReportsTruncation) {
  char field[8];
  EXPECT_TRUE(SetText(field, "abc"));
  EXPECT_EQ(TextOf(field), "abc");
  EXPECT_FALSE(SetText(field, "abcdefghij"));
  EXPECT_EQ(TextOf(field), "abcdefg");
  EXPECT_EQ(field[7], '\0');
  EXPECT_EQ(TextCapacity(field), 7u);
}

TEST(TextFieldTest, TextOfStopsAtTheArrayEndWithoutTerminator) {
  char field[4] = {'a', 'b', 'c', 'd'};
  EXPECT_EQ(TextOf(field), "abcd");
}

TEST(StatusTest, OkStatusSaysOk) {
  const Status ok;
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.code(), DDS_RETCODE_OK);
  EXPECT_EQ(ok.ToString(), "OK");
  EXPECT_TRUE(Status(5, "dds_take").ok());  // a positive count is success
}

TEST(StatusTest, ErrorTextNamesCallTopicAndCycloneMessage) {
  const Status timeout(DDS_RETCODE_TIMEOUT, "dds_write", "handpick_operator_command");
  EXPECT_FALSE(timeout);
  EXPECT_EQ(timeout.message(), "Timeout");
  EXPECT_EQ(timeout.ToString(), "dds_write on handpick_operator_command failed: Timeout (code " +
                                    std::to_string(DDS_RETCODE_TIMEOUT) + ")");
}

TEST(StatusTest, ResultCarriesValueOrStatus) {
  const Result<int> good(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  const Result<int> bad(Status(DDS_RETCODE_BAD_PARAMETER, "dds_take"));
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "Bad Parameter");
}

TEST(StatusTest, ThrowIfErrorExplainsWhatToDo) {
  EXPECT_EQ(ThrowIfError(7, "x", "y"), 7);
  try {
    ThrowIfError(DDS_RETCODE_ERROR, "cannot create DDS domain 3", "check the profile");
    FAIL() << "no exception";
  } catch (const DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_ERROR);
    EXPECT_THAT(e.what(), HasSubstr("cannot create DDS domain 3: Error"));
    EXPECT_THAT(e.what(), HasSubstr("check the profile"));
  }
}

}  // namespace
}  // namespace handpick::dds
