#include "operator_station/monitor/human_text.h"

#include <gtest/gtest.h>

#include "shared/dds/text_field.h"
#include "shared/wire/sample_json.h"

namespace handpick::monitor {
namespace {

TEST(HumanText, OneLinePerFieldAndOnePerArrayElement) {
  handpick_JointState s{};
  dds::SetText(s.robot_id, "arm1");
  s.seq = 5;
  s.joints[1].position_rad = 0.5;
  const std::string text = FormatHuman("joint_state arm1", wire::ToJson(s));
  EXPECT_EQ(text.rfind("joint_state arm1\n", 0), 0u) << text;
  EXPECT_NE(text.find("\n  seq: 5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  joints:\n    waist {"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    shoulder {error_flags: 0, goal_rad: 0.0, load_fraction: 0.0, "
                      "position_rad: 0.5,"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n    elbow {"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    wrist_pitch {"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  tools:\n    wrist_twist {"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    gripper {"), std::string::npos) << text;
  EXPECT_EQ(text.find("[0]"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(HumanText, ElementsOfOtherArraysKeepTheirIndex) {
  handpick_RobotStatus s{};
  s.self_check_count = 2;
  const std::string text = FormatHuman("robot_status arm1", wire::ToJson(s));
  EXPECT_NE(text.find("\n  self_check:\n    [0] {"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    [1] {"), std::string::npos) << text;
}

TEST(HumanText, InlineValues) {
  EXPECT_EQ(InlineText(nlohmann::json("arm1")), "arm1");
  EXPECT_EQ(InlineText(nlohmann::json("")), "\"\"");
  EXPECT_EQ(InlineText(nlohmann::json{{"x", 1}, {"y", 2.5}}), "{x: 1, y: 2.5}");
  EXPECT_EQ(InlineText(nlohmann::json::array({1, 2})), "[1, 2]");
  EXPECT_EQ(InlineText(nlohmann::json(true)), "true");
}

}  // namespace
}  // namespace handpick::monitor
