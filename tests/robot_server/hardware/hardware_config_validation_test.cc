// Every bad parameter of ToolDriversConfig and SimBusConfig is refused, naming its field.
#include "robot_server/hardware/hardware_config_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "robot_server/hardware/sim/sim_bus_config_validation.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_config_validation.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {
namespace {

using ::testing::Contains;
using ::testing::Field;

config::RobotConfig Defaults() { return config::LoadRobotConfig(std::nullopt); }

struct BadToolParameter {
  const char* field;
  std::function<void(config::ToolDriversConfig*)> spoil;
};

class ToolDriversConfigTest : public ::testing::TestWithParam<BadToolParameter> {};

TEST(ToolDriversConfigDefaultsTest, ShippedDefaultsAreClean) {
  EXPECT_TRUE(ValidateToolDriversConfig(Defaults().tools()).empty());
  auto tools = Defaults().tools();
  tools.set_backend("linux");
  EXPECT_TRUE(ValidateToolDriversConfig(tools).empty());
}

TEST_P(ToolDriversConfigTest, IsRefusedNamingTheField) {
  auto tools = Defaults().tools();
  GetParam().spoil(&tools);
  const auto issues = ValidateToolDriversConfig(tools);
  EXPECT_THAT(issues, Contains(Field(&config::ConfigIssue::field, std::string(GetParam().field))))
      << DescribeIssues("issues:", issues);
}

INSTANTIATE_TEST_SUITE_P(
    EveryParameter, ToolDriversConfigTest,
    ::testing::Values(
        BadToolParameter{"tools.backend", [](auto* t) { t->set_backend("gpio"); }},
        BadToolParameter{"tools.gripper.min_pulse_us",
                         [](auto* t) { t->mutable_gripper()->set_min_pulse_us(2600); }},
        BadToolParameter{"tools.gripper.min_pulse_us",
                         [](auto* t) { t->mutable_gripper()->set_min_pulse_us(0); }},
        BadToolParameter{"tools.gripper.max_pulse_us",
                         [](auto* t) { t->mutable_gripper()->set_max_pulse_us(500); }},
        BadToolParameter{"tools.gripper.max_pulse_us",
                         [](auto* t) { t->mutable_gripper()->set_period_us(2000); }},
        BadToolParameter{"tools.wrist_twist.period_us",
                         [](auto* t) { t->mutable_wrist_twist()->set_period_us(0); }},
        BadToolParameter{"tools.wrist_twist.range_deg",
                         [](auto* t) { t->mutable_wrist_twist()->set_range_deg(0); }},
        BadToolParameter{"tools.wrist_twist.max_deg",
                         [](auto* t) { t->mutable_wrist_twist()->set_range_deg(180); }},
        BadToolParameter{"tools.gripper.min_deg",
                         [](auto* t) {
                           t->mutable_gripper()->set_min_deg(200);
                           t->mutable_gripper()->set_max_deg(100);
                         }},
        BadToolParameter{"tools.gripper.min_deg",
                         [](auto* t) { t->mutable_gripper()->set_min_deg(-5); }},
        BadToolParameter{"tools.gripper.initial_deg",
                         [](auto* t) { t->mutable_gripper()->set_max_deg(30); }},
        BadToolParameter{"tools.wrist_twist.seconds_per_60deg",
                         [](auto* t) { t->mutable_wrist_twist()->set_seconds_per_60deg(0); }},
        BadToolParameter{"tools.cutter_max_on_s", [](auto* t) { t->set_cutter_max_on_s(0); }},
        BadToolParameter{"tools.cutter_max_on_s", [](auto* t) { t->set_cutter_max_on_s(120); }},
        BadToolParameter{"tools.cutter_spin_up_s", [](auto* t) { t->set_cutter_spin_up_s(-1); }},
        BadToolParameter{"tools.wrist_twist.pwm_channel",
                         [](auto* t) {
                           t->set_backend("linux");
                           t->mutable_wrist_twist()->set_pwm_channel(0);
                         }},
        BadToolParameter{"tools.cutter_gpio_chip",
                         [](auto* t) {
                           t->set_backend("linux");
                           t->set_cutter_gpio_chip("");
                         }},
        BadToolParameter{"tools.sysfs_root", [](auto* t) {
                           t->set_backend("linux");
                           t->set_sysfs_root("");
                         }}));

struct BadSimParameter {
  const char* field;
  std::function<void(config::ServoBusConfig*)> spoil;
};

class SimBusConfigTest : public ::testing::TestWithParam<BadSimParameter> {};

TEST(SimBusConfigDefaultsTest, ShippedDefaultsAreClean) {
  EXPECT_TRUE(ValidateSimJointBusConfig(Defaults().servo_bus()).empty());
}

TEST_P(SimBusConfigTest, IsRefusedNamingTheField) {
  auto bus = Defaults().servo_bus();
  GetParam().spoil(&bus);
  const auto issues = ValidateSimJointBusConfig(bus);
  EXPECT_THAT(issues, Contains(Field(&config::ConfigIssue::field, std::string(GetParam().field))))
      << DescribeIssues("issues:", issues);
}

INSTANTIATE_TEST_SUITE_P(
    EveryParameter, SimBusConfigTest,
    ::testing::Values(
        BadSimParameter{"servo_bus.sim.clock",
                        [](auto* b) { b->mutable_sim()->set_clock("wall"); }},
        BadSimParameter{"servo_bus.sim.upper_arm_mass_kg",
                        [](auto* b) { b->mutable_sim()->set_upper_arm_mass_kg(-0.1); }},
        BadSimParameter{"servo_bus.sim.forearm_mass_kg",
                        [](auto* b) { b->mutable_sim()->set_forearm_mass_kg(-1); }},
        BadSimParameter{"servo_bus.sim.hand_mass_kg",
                        [](auto* b) { b->mutable_sim()->set_hand_mass_kg(50); }},
        BadSimParameter{"servo_bus.sim.hand_com_m",
                        [](auto* b) { b->mutable_sim()->set_hand_com_m(-0.01); }},
        BadSimParameter{"servo_bus.sim.ambient_c",
                        [](auto* b) { b->mutable_sim()->set_ambient_c(99); }},
        BadSimParameter{"servo_bus.sim.full_load_rise_c",
                        [](auto* b) { b->mutable_sim()->set_full_load_rise_c(0); }},
        BadSimParameter{"servo_bus.sim.thermal_time_constant_s",
                        [](auto* b) { b->mutable_sim()->set_thermal_time_constant_s(0); }},
        BadSimParameter{"servo_bus.sim.overheat_c",
                        [](auto* b) { b->mutable_sim()->set_overheat_c(20); }},
        BadSimParameter{"servo_bus.sim.supply_voltage_v",
                        [](auto* b) { b->mutable_sim()->set_supply_voltage_v(0); }},
        BadSimParameter{"servo_bus.sim.supply_resistance_ohm",
                        [](auto* b) { b->mutable_sim()->set_supply_resistance_ohm(-1); }},
        BadSimParameter{"servo_bus.sim.voltage_noise_v",
                        [](auto* b) { b->mutable_sim()->set_voltage_noise_v(-0.1); }},
        BadSimParameter{"servo_bus.sim.min_voltage_v",
                        [](auto* b) { b->mutable_sim()->set_min_voltage_v(12.5); }},
        BadSimParameter{"servo_bus.wrist_pitch.model",
                        [](auto* b) { b->mutable_wrist_pitch()->set_model("xl320"); }},
        BadSimParameter{"servo_bus.shoulder.direction",
                        [](auto* b) { b->mutable_shoulder()->set_direction(0); }},
        BadSimParameter{"servo_bus.wrist_pitch.zero_offset_ticks",
                        [](auto* b) { b->mutable_wrist_pitch()->set_zero_offset_ticks(2048); }}));

TEST(LoadedConfigTest, PulseRangeOutOfOrderInAFileNamesTheField) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "handpick_bad_tools.pbtxt";
  std::ofstream(path) << "tools { gripper { min_pulse_us: 2600 } }\n";
  try {
    config::LoadRobotConfig(path);
    FAIL() << "min_pulse_us above max_pulse_us was accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("tools.gripper.min_pulse_us"));
  }
  std::filesystem::remove(path);
}

// A servo_bus mistake in a file: refused at load with FILE:LINE:COL: field, as the schema's own.
struct BadServoFile {
  const char* text;   // the file, one field per line
  const char* where;  // ":LINE:COL: field" expected after the file name
  const char* reason;
};

class ServoBusFileTest : public ::testing::TestWithParam<BadServoFile> {};

TEST_P(ServoBusFileTest, IsRefusedAtLoadWithFileLineAndField) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "handpick_bad_servo_bus.pbtxt";
  std::ofstream(path) << GetParam().text;
  try {
    LoadCheckedRobotConfig(path);
    ADD_FAILURE() << "accepted:\n" << GetParam().text;
  } catch (const config::ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr(path.string() + GetParam().where));
    EXPECT_THAT(error.what(), ::testing::HasSubstr(GetParam().reason));
  }
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    EveryServoField, ServoBusFileTest,
    ::testing::Values(
        BadServoFile{"servo_bus {\n  backend: \"dynamxel\"\n}\n",
                     ":2:3: servo_bus.backend:", "unknown joint bus backend \"dynamxel\""},
        BadServoFile{"servo_bus {\n  waist {\n    model: \"mx64\"\n  }\n}\n",
                     ":3:5: servo_bus.waist.model:", "unknown servo model \"mx64\""},
        BadServoFile{
            "servo_bus {\n  backend: \"dynamixel\"\n  elbow {\n    model: \"mx106\"\n  }\n}\n",
            ":4:5: servo_bus.elbow.model:", "use \"mx28-p1\", \"mx28-p2\" or \"ax12a\""},
        BadServoFile{"servo_bus {\n  elbow {\n    id: 2\n  }\n}\n",
                     ":3:5: servo_bus.elbow.id:", "id 2 is also servo_bus.shoulder.id"},
        BadServoFile{
            "servo_bus {\n  wrist_pitch {\n    max_position_ticks: 4095\n  }\n}\n",
            ":3:5: servo_bus.wrist_pitch.max_position_ticks:", "0 … 1023 ticks for AX-12A"},
        BadServoFile{"servo_bus {\n  waist {\n    min_position_ticks: 4096\n    "
                     "max_position_ticks: 4096\n  }\n}\n",
                     ":3:5: servo_bus.waist.min_position_ticks:", "0 … 4095 ticks"},
        BadServoFile{"servo_bus {\n  backend: \"dynamixel\"\n  shoulder {\n    "
                     "zero_offset_ticks: 5000\n  }\n}\n",
                     ":4:5: servo_bus.shoulder.zero_offset_ticks:", "0 … 4095 ticks"},
        BadServoFile{"servo_bus {\n  waist {\n    direction: 0\n  }\n}\n",
                     ":3:5: servo_bus.waist.direction:", "1 or -1"},
        BadServoFile{"tools {\n  backend: \"gpio\"\n}\n", ":2:3: tools.backend:", "gpio"},
        BadServoFile{"self_check {\n  step_deg: 2\n  follow_tolerance_deg: 1.5\n}\n",
                     ":3:3: self_check.follow_tolerance_deg:", "below half of self_check.step_deg"},
        BadServoFile{
            "motion {\n  elbow { max_speed_deg_s: 20 }\n}\nself_check {\n  speed_deg_s: "
            "30\n}\n",
            ":5:3: self_check.speed_deg_s:", "slowest joint's motion max_speed_deg_s (20"}));

TEST(ServoBusFileTest, ShippedRobotConfigsPassTheLoadTimeChecks) {
  EXPECT_TRUE(CheckRobotHardwareConfig(Defaults()).empty());
  EXPECT_NO_THROW(LoadCheckedRobotConfig(std::nullopt));
  const char* source_dir = std::getenv("HANDPICK_SOURCE_DIR");
  if (source_dir == nullptr) GTEST_SKIP() << "run through ctest, which sets HANDPICK_SOURCE_DIR";
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(source_dir) / "deploy")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".pbtxt" || name.rfind("robot", 0) != 0) continue;
    EXPECT_NO_THROW(LoadCheckedRobotConfig(entry.path())) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

}  // namespace
}  // namespace handpick::hardware
