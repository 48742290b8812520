// handpick-dxl cannot damage a setup: against handpick-virtual-bus (a separate process on a
// pty) every refused write, set-id and set-baud says why and leaves the bus as it was; changes
// a servo keeps are confirmed (prompt or --yes); setup and calibrate are driven through stdin
// while the test plugs servos and moves joints as the person would. A missing serial device is
// one clear message from handpick-dxl and from robot_server.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/robot_server/hardware/dynamixel/virtual_bus_process.h"
#include "tests/support/built_program.h"
#include "tests/support/interactive_process.h"
#include "tests/support/process_run.h"

namespace handpick::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace std::chrono_literals;

std::string Dxl() { return BuiltProgram("robot_server/tools/dxl/handpick-dxl"); }

class DxlSafetyTest : public ::testing::Test {
 protected:
  void Serve(const std::string& servos, const std::vector<std::string>& extra = {}) {
    bus_ = std::make_unique<VirtualBusProcess>("dxl_safety", servos, extra);
  }
  std::vector<std::string> Args(std::vector<std::string> command) const {
    std::vector<std::string> args = {"--device", bus_->link()};
    args.insert(args.end(), command.begin(), command.end());
    return args;
  }
  ProcessResult Run(std::vector<std::string> command) const {
    return RunProcess(Dxl(), Args(std::move(command)), 60s);
  }
  // The bus's servos (ids, models, positions, goals, rates) without the control's "ok".
  std::string Status() const { return bus_->Command("status"); }

  std::unique_ptr<VirtualBusProcess> bus_;
};

struct Refusal {
  std::vector<std::string> command;
  const char* says;
};

TEST_F(DxlSafetyTest, EveryUnsafeChangeIsRefusedAndNothingChanges) {
  Serve("1:mx28-p1,2:mx28-p1,3:mx28-p2,4:ax12a,3:mx28-p2:57600", {"--emulate-baud"});
  const std::vector<Refusal> refusals = {
      {{"write", "2", "goal_position", "10"}, "10 rad (raw 6519) is out of range"},
      {{"write", "2", "goal_position", "4096", "--raw"}, "raw 4096 is out of range"},
      {{"write", "4", "goal_position", "1024", "--raw"}, "accepts raw 0 … 1023"},
      {{"write", "2", "id", "300", "--raw"}, "is not an id 0 … 252"},
      {{"write", "1", "torque_enable", "2"}, "accepts raw 0 … 1"},
      {{"write", "1", "moving_speed", "1000"}, "out of range"},
      {{"write", "1", "present_position", "1"}, "read-only"},
      {{"write", "2", "max_voltage_limit", "30"}, "out of range"},
      {{"set-id", "1", "4"}, "id 4 is already taken by a AX-12A"},
      {{"write", "1", "id", "2"}, "id 2 is already taken"},
      {{"set-id", "1", "1"}, "already has id 1"},
      {{"set-baud", "3", "12345"}, "12345 bit/s is not a standard rate of MX-28 (Protocol 2.0)"},
      {{"set-baud", "3", "57600"}, "at 57600 bit/s id 3 is already taken"},
      {{"set-baud", "2", "1000000"}, "already runs at 1000000 bit/s"},
      {{"set-baud", "2", "99", "--raw"}, "20000 bit/s is not a standard rate"},
      {{"set-baud", "2", "253", "--raw"}, "raw 253 is out of range"},
  };
  const std::string before = Status();
  ASSERT_THAT(before, HasSubstr("id 4 ax12a")) << before;
  for (const Refusal& refusal : refusals) {
    std::vector<std::string> command = refusal.command;
    command.push_back("--yes");  // refused for the value, not for a missing confirmation
    const ProcessResult result = Run(command);
    EXPECT_NE(result.exit_code, 0) << refusal.says;
    EXPECT_THAT(result.err, HasSubstr(refusal.says));
    EXPECT_THAT(result.err, Not(HasSubstr("Traceback")));
    EXPECT_EQ(Status(), before) << "the bus changed after: " << refusal.says;
  }
}

TEST_F(DxlSafetyTest, ChangesTheServoKeepsWaitForAYes) {
  Serve("1:mx28-p1,2:mx28-p1,4:ax12a");
  const std::string before = Status();
  // stdin is /dev/null: no answer is no.
  ProcessResult result = Run({"set-id", "2", "7"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.err, HasSubstr("not confirmed; nothing was written"));
  result = Run({"write", "4", "cw_angle_limit", "100", "--raw"});
  EXPECT_THAT(result.err, HasSubstr("not confirmed"));
  EXPECT_EQ(Status(), before);

  {  // answered "n" at the prompt
    InteractiveProcess dxl(Dxl(), Args({"write", "4", "return_delay_time", "100"}));
    ASSERT_TRUE(dxl.WaitFor("[y/N]", 30s)) << dxl.output();
    dxl.Send("n");
    EXPECT_NE(dxl.Finish(30s).exit_code, 0);
    EXPECT_EQ(Status(), before);
  }
  {  // answered "y"
    InteractiveProcess dxl(Dxl(), Args({"write", "4", "return_delay_time", "100"}));
    ASSERT_TRUE(dxl.WaitFor("kept in the servo's EEPROM after power-off. [y/N]", 30s));
    dxl.Send("y");
    const ProcessResult done = dxl.Finish(30s);
    EXPECT_EQ(done.exit_code, 0) << done.err;
  }
  result = Run({"--json", "read", "4", "return_delay_time"});
  EXPECT_THAT(result.out, HasSubstr("\"value\":100.0"));

  result = Run({"--yes", "set-id", "2", "7"});  // --yes: no question
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.err, Not(HasSubstr("[y/N]")));
  EXPECT_THAT(Status(), HasSubstr("id 7 mx28-p1"));
  EXPECT_THAT(Status(), Not(HasSubstr("id 2 mx28-p1")));
  // A RAM item (goal position) needs no confirmation.
  EXPECT_EQ(Run({"write", "7", "goal_position", "1.0"}).exit_code, 0);
}

TEST_F(DxlSafetyTest, SetBaudMovesTheServoToTheNewRateOnly) {
  Serve("1:mx28-p1,2:mx28-p1", {"--emulate-baud"});
  const ProcessResult result = Run({"set-baud", "2", "57600", "--yes"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(Run({"--baud", "57600", "ping", "2"}).exit_code, 0);
  EXPECT_NE(Run({"ping", "2"}).exit_code, 0);  // no longer at 1 Mbit/s
  EXPECT_EQ(Run({"ping", "1"}).exit_code, 0);  // the other servo stayed
}

TEST_F(DxlSafetyTest, MissingDeviceIsOneClearMessage) {
  const ProcessResult dxl =
      RunProcess(Dxl(), {"--device", "/dev/ttyUSB_missing", "ping", "1"}, 30s);
  EXPECT_EQ(dxl.exit_code, 1);
  EXPECT_THAT(dxl.err, HasSubstr("serial device /dev/ttyUSB_missing does not exist"));
  EXPECT_THAT(dxl.err, HasSubstr("dialout"));
  const ProcessResult server =
      RunProcess(BuiltProgram("robot_server/server/robot_server"),
                 {"--hardware", "dynamixel:/dev/ttyUSB_missing", "--duration", "1"}, 60s);
  EXPECT_NE(server.exit_code, 0);
  EXPECT_THAT(server.err, HasSubstr("serial device /dev/ttyUSB_missing does not exist"));
  EXPECT_THAT(server.err, HasSubstr("dialout"));
  EXPECT_THAT(server.err, Not(HasSubstr("bring-up attempt")));
}

// New servos all at the factory id 1 and 57600 bit/s, connected one at a time.
TEST_F(DxlSafetyTest, SetupGivesEachServoItsIdAndRateOneAtATime) {
  Serve(
      "1:mx28-p1:57600,1:mx28-p1:57600:unplugged,1:mx28-p1:57600:unplugged,"
      "1:ax12a:unplugged",
      {"--emulate-baud"});
  InteractiveProcess dxl(Dxl(), Args({"--yes", "setup"}));
  const char* joints[] = {"waist", "shoulder", "elbow", "wrist_pitch"};
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(dxl.WaitFor("Connect ONLY the " + std::string(joints[i]) + " servo", 60s))
        << dxl.output();
    if (i > 0) {
      ASSERT_EQ(bus_->Command("plug " + std::to_string(i) + " off"), "ok\n");
      ASSERT_EQ(bus_->Command("plug " + std::to_string(i + 1) + " on"), "ok\n");
    }
    dxl.Send("");
  }
  ASSERT_TRUE(dxl.WaitFor("Connect ALL servos", 120s)) << dxl.output();
  for (int i = 1; i <= 4; ++i) bus_->Command("plug " + std::to_string(i) + " on");
  dxl.Send("");
  const ProcessResult result = dxl.Finish(60s);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("servo_bus {"));
  EXPECT_THAT(result.out, HasSubstr("wrist_pitch { id: 4 model: \"ax12a\" }"));
  const std::string status = Status();
  for (const char* servo : {"id 1 mx28-p1", "id 2 mx28-p1", "id 3 mx28-p1", "id 4 ax12a"}) {
    EXPECT_THAT(status, HasSubstr(servo)) << status;
  }
  EXPECT_THAT(status, Not(HasSubstr("baud 57142"))) << "a servo kept its factory rate";
  EXPECT_EQ(Run({"scan", "--ids", "0-5"}).exit_code, 0);
}

TEST_F(DxlSafetyTest, SetupRefusesWhenAnEarlierServoIsStillConnected) {
  Serve("1:mx28-p1:57600,1:mx28-p1:57600:unplugged", {"--emulate-baud"});
  InteractiveProcess dxl(Dxl(), Args({"--yes", "setup"}));
  ASSERT_TRUE(dxl.WaitFor("Connect ONLY the waist servo", 60s));
  dxl.Send("");
  ASSERT_TRUE(dxl.WaitFor("Connect ONLY the shoulder servo", 60s)) << dxl.output();
  bus_->Command("plug 2 on");  // the waist servo stays connected too
  dxl.Send("");
  const ProcessResult result = dxl.Finish(120s);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.err, HasSubstr("the waist servo (id 1) is still connected"));
}

class DxlCalibrateTest : public DxlSafetyTest {
 protected:
  void SetUp() override {
    Serve("1:mx28-p1,2:mx28-p1,3:mx28-p1,4:ax12a");
    output_ = (bus_->dir() / "calibrated.pbtxt").string();
  }
  // Runs calibrate, setting the zero pose and then the check pose with `moves` (one list of
  // "move ID TICKS" per pose) when asked.
  ProcessResult Calibrate(const std::vector<std::string>& zero,
                          const std::vector<std::string>& check) {
    InteractiveProcess dxl(Dxl(), Args({"calibrate", "--output", output_}));
    EXPECT_TRUE(dxl.WaitFor("ZERO pose", 60s)) << dxl.output();
    for (const std::string& move : zero) EXPECT_EQ(bus_->Command(move), "ok\n") << move;
    dxl.Send("");
    EXPECT_TRUE(dxl.WaitFor("CHECK pose", 60s)) << dxl.output();
    for (const std::string& move : check) EXPECT_EQ(bus_->Command(move), "ok\n") << move;
    dxl.Send("");
    return dxl.Finish(60s);
  }
  std::string output_;
};

TEST_F(DxlCalibrateTest, WritesAConfigurationRobotServerLoads) {
  for (const char* id : {"1", "2", "3", "4"}) {  // calibrate must release them to be moved
    ASSERT_EQ(Run({"write", id, "torque_enable", "1"}).exit_code, 0);
  }
  // Zero pose; then each joint turned by the check pose's 90° (the elbow's servo is mounted
  // mirrored: it turns the other way). AX-12A: 1024 ticks over 300°, 90° = 307 ticks.
  const ProcessResult result =
      Calibrate({"move 1 2148", "move 2 1024", "move 3 2048", "move 4 512"},
                {"move 1 3172", "move 2 2048", "move 3 3072", "move 4 205"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.err, HasSubstr("Torque is OFF"));
  ASSERT_TRUE(std::filesystem::exists(output_));
  const ProcessResult loaded = RunProcess(BuiltProgram("robot_server/server/robot_server"),
                                          {"--print-config", "--config", output_}, 60s);
  ASSERT_EQ(loaded.exit_code, 0) << loaded.err;
  EXPECT_THAT(loaded.out, HasSubstr("backend: \"dynamixel\""));
  std::ifstream file(output_);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("waist {\n    id: 1\n    model: \"mx28-p1\"\n    zero_offset_ticks: "
                              "2148\n    direction: 1"));
  EXPECT_THAT(text, HasSubstr("zero_offset_ticks: 1024\n    direction: 1"));
  EXPECT_THAT(text, HasSubstr("zero_offset_ticks: 2048\n    direction: -1"));
  EXPECT_THAT(text, HasSubstr("zero_offset_ticks: 512\n    direction: 1"));
  // The shoulder's 0° … 180° from zero 1024 upwards: ticks 1024 … 3072.
  EXPECT_THAT(text, HasSubstr("zero_offset_ticks: 1024\n    direction: 1\n    min_position_ticks: "
                              "1024\n    max_position_ticks: 3072"));
  EXPECT_THAT(Status(), Not(HasSubstr("torque 1")));
}

TEST_F(DxlCalibrateTest, RefusesAPoseTheKinematicsDoNotConfirm) {
  // The elbow was turned 60° instead of 90°: the gripper misses the marked pose by centimetres.
  const ProcessResult result =
      Calibrate({"move 1 2048", "move 2 1024", "move 3 2048", "move 4 512"},
                {"move 1 3072", "move 2 2048", "move 3 2731", "move 4 205"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.err, HasSubstr("mm from the marked one"));
  EXPECT_FALSE(std::filesystem::exists(output_));
}

TEST_F(DxlCalibrateTest, RefusesAJointThatDidNotMove) {
  const ProcessResult result =
      Calibrate({"move 1 2048", "move 2 1024", "move 3 2048", "move 4 512"},
                {"move 1 3072", "move 2 2048", "move 3 3072", "move 4 512"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.err, HasSubstr("wrist_pitch: turned only 0°"));
  EXPECT_FALSE(std::filesystem::exists(output_));
}

// The two examples: refused by --print-config with file:line:field, in both programs.
TEST(ServoConfigAtLoadTest, PrintConfigRefusesUnknownModelAndBackendWithTheirLocation) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dxl_bad_servo_bus_" + std::to_string(::getpid()) + ".pbtxt");
  std::ofstream(path) << "servo_bus {\n  backend: \"dynamxel\"\n  waist { model: \"mx64\" }\n}\n";
  for (const std::string& program : {BuiltProgram("robot_server/server/robot_server"), Dxl()}) {
    const ProcessResult result =
        RunProcess(program, {"--print-config", "--config", path.string()}, 30s);
    EXPECT_EQ(result.exit_code, 2) << program;
    EXPECT_THAT(result.err, HasSubstr(path.string() + ":2:3: servo_bus.backend: unknown joint bus "
                                                      "backend \"dynamxel\""));
    EXPECT_THAT(result.err, HasSubstr(path.string() + ":3:11: servo_bus.waist.model: unknown "
                                                      "servo model \"mx64\""));
    EXPECT_TRUE(result.out.empty()) << "a refused configuration was printed";
  }
  std::filesystem::remove(path);
}

TEST(DxlHelpTest, GuidedCommandsDescribeTheirSteps) {
  const ProcessResult calibrate = RunProcess(Dxl(), {"calibrate", "--help"}, 30s);
  EXPECT_EQ(calibrate.exit_code, 0);
  EXPECT_THAT(calibrate.out, HasSubstr("CHECK pose (waist 90°, shoulder 90°, elbow -90°"));
  const ProcessResult setup = RunProcess(Dxl(), {"setup", "--help"}, 30s);
  EXPECT_THAT(setup.out, HasSubstr("connect only that servo"));
}

}  // namespace
}  // namespace handpick::testing
