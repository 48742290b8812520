#include <gtest/gtest.h>

#include <set>
#include <string>

#include "robot_server/hardware/joint_bus_interface.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"

namespace handpick::hardware {
namespace {

TEST(BusStatusNameTest, EveryStatusHasItsOwnReadableName) {
  std::set<std::string_view> names;
  for (int raw = 0; raw <= static_cast<int>(BusStatus::kNotFound); ++raw) {
    const auto name = BusStatusName(static_cast<BusStatus>(raw));
    EXPECT_NE(name, "unknown") << raw;
    EXPECT_FALSE(name.empty());
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(BusStatus::kNotFound) + 1);
  EXPECT_EQ(BusStatusName(BusStatus::kTimeout), "timeout");
  EXPECT_EQ(BusStatusName(static_cast<BusStatus>(200)), "unknown");
}

TEST(ToolStatusNameTest, EveryStatusHasItsOwnReadableName) {
  std::set<std::string_view> names;
  for (int raw = 0; raw <= static_cast<int>(ToolStatus::kCutterTimeLimit); ++raw) {
    const auto name = ToolStatusName(static_cast<ToolStatus>(raw));
    EXPECT_NE(name, "unknown") << raw;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(ToolStatus::kCutterTimeLimit) + 1);
  EXPECT_EQ(ToolStatusName(static_cast<ToolStatus>(200)), "unknown");
}

TEST(JointNameTest, NamesMatchTheConfigFields) {
  EXPECT_EQ(JointName(Joint::kWaist), "waist");
  EXPECT_EQ(JointName(Joint::kWristPitch), "wrist_pitch");
}

}  // namespace
}  // namespace handpick::hardware
