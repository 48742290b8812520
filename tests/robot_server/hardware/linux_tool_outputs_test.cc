// The linux backend against a fake sysfs tree (files as the kernel would have them) and a
// mocked GPIO line; the real libgpiod opener against a chip that does not exist.
#include "robot_server/hardware/tool_drivers/linux_tool_outputs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "robot_server/hardware/tool_drivers/tool_drivers.h"
#include "robot_server/hardware/tool_drivers/tool_drivers_factory.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;
using ::testing::Return;

void WriteFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Real file writes plus what the kernel does on export/unexport; records every write.
class FakeKernelSysfs : public SysfsIoInterface {
 public:
  explicit FakeKernelSysfs(fs::path root) : root_(std::move(root)) {}
  bool Write(const std::string& path, std::string_view value, std::string* error) override {
    if (!real_.Write(path, value, error)) return false;
    writes.emplace_back(fs::relative(path, root_).string(), std::string(value));
    const fs::path file(path);
    const fs::path channel = file.parent_path() / ("pwm" + std::string(value));
    if (file.filename() == "export") CreateChannel(channel);
    if (file.filename() == "unexport") fs::remove_all(channel);
    return true;
  }
  bool Exists(const std::string& path) const override { return real_.Exists(path); }
  static void CreateChannel(const fs::path& dir) {
    fs::create_directories(dir);
    for (const char* name : {"period", "duty_cycle", "enable", "polarity"}) {
      WriteFile(dir / name, "0\n");
    }
  }

  std::vector<std::pair<std::string, std::string>> writes;

 private:
  fs::path root_;
  PosixSysfsIo real_;
};

class MockGpioLine : public GpioLineInterface {
 public:
  MOCK_METHOD(bool, SetValue, (bool), (override));
  MOCK_METHOD(std::string_view, last_error, (), (const, override));
};

class LinuxToolOutputsTest : public ::testing::Test {
 protected:
  LinuxToolOutputsTest() {
    fs::remove_all(root_);
    chip_ = root_ / "class/pwm/pwmchip0";
    fs::create_directories(chip_);
    for (const char* name : {"export", "unexport"}) WriteFile(chip_ / name, "");
    WriteFile(chip_ / "npwm", "2\n");
    config_ = config::LoadRobotConfig(std::nullopt).tools();
    config_.set_backend("linux");
    config_.set_sysfs_root(root_.string());
  }
  ~LinuxToolOutputsTest() override { fs::remove_all(root_); }

  // Drivers over the fake tree; `line` receives the GPIO calls.
  std::unique_ptr<ToolDrivers> MakeDrivers() {
    auto line = std::make_unique<::testing::NiceMock<MockGpioLine>>();
    line_ = line.get();
    ON_CALL(*line_, SetValue).WillByDefault(Return(true));
    return std::make_unique<ToolDrivers>(
        config_, std::make_unique<LinuxToolOutputs>(config_, &sysfs_, std::move(line)), "linux");
  }

  // A fresh fake sysfs root per test.
  static fs::path TestRoot() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    return fs::path(::testing::TempDir()) / ("handpick_sysfs_" + std::string(test->name()));
  }

  fs::path root_ = TestRoot();
  fs::path chip_;
  config::ToolDriversConfig config_;
  FakeKernelSysfs sysfs_{root_};
  MockGpioLine* line_ = nullptr;
  const ToolClock::time_point t0_{};
};

const std::string kChip = "class/pwm/pwmchip0/";

TEST_F(LinuxToolOutputsTest, OpenExportsConfiguresAndEnablesLast) {
  auto drivers = MakeDrivers();
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk) << drivers->last_error();
  EXPECT_THAT(
      sysfs_.writes,
      ElementsAre(Pair(kChip + "export", "0"), Pair(kChip + "pwm0/duty_cycle", "0"),
                  Pair(kChip + "pwm0/period", "20000000"),
                  Pair(kChip + "pwm0/duty_cycle", "796296"), Pair(kChip + "pwm0/enable", "1"),
                  Pair(kChip + "export", "1"), Pair(kChip + "pwm1/duty_cycle", "0"),
                  Pair(kChip + "pwm1/period", "20000000"),
                  Pair(kChip + "pwm1/duty_cycle", "1500000"), Pair(kChip + "pwm1/enable", "1")));
  EXPECT_EQ(ReadFile(chip_ / "pwm1/duty_cycle"), "1500000");
  EXPECT_EQ(ReadFile(chip_ / "pwm0/enable"), "1");
}

TEST_F(LinuxToolOutputsTest, AngleCommandsWriteOnlyTheDutyCycle) {
  auto drivers = MakeDrivers();
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  sysfs_.writes.clear();
  ASSERT_EQ(drivers->SetGripperAngle(270), ToolStatus::kOk);
  ASSERT_EQ(drivers->SetWristTwistAngle(0), ToolStatus::kOk);
  EXPECT_THAT(sysfs_.writes, ElementsAre(Pair(kChip + "pwm0/duty_cycle", "2500000"),
                                         Pair(kChip + "pwm1/duty_cycle", "500000")));
  EXPECT_EQ(ReadFile(chip_ / "pwm0/duty_cycle"), "2500000");
}

TEST_F(LinuxToolOutputsTest, CloseSwitchesTheCutterOffThenDisablesAndUnexports) {
  auto drivers = MakeDrivers();
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  sysfs_.writes.clear();
  EXPECT_CALL(*line_, SetValue(false)).WillOnce(Return(true));
  drivers->Close();
  EXPECT_THAT(sysfs_.writes,
              ElementsAre(Pair(kChip + "pwm0/enable", "0"), Pair(kChip + "unexport", "0"),
                          Pair(kChip + "pwm1/enable", "0"), Pair(kChip + "unexport", "1")));
  EXPECT_FALSE(fs::exists(chip_ / "pwm0"));
}

TEST_F(LinuxToolOutputsTest, AChannelExportedBeforehandIsLeftExported) {
  FakeKernelSysfs::CreateChannel(chip_ / "pwm0");
  auto drivers = MakeDrivers();
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  EXPECT_EQ(sysfs_.writes.front(), std::make_pair(kChip + "pwm0/duty_cycle", std::string("0")));
  drivers->Close();
  EXPECT_EQ(std::count(sysfs_.writes.begin(), sysfs_.writes.end(),
                       std::make_pair(kChip + "unexport", std::string("0"))),
            0);
  EXPECT_TRUE(fs::exists(chip_ / "pwm0"));
}

TEST_F(LinuxToolOutputsTest, MissingChipIsReportedWithItsPathAndField) {
  config_.mutable_wrist_twist()->set_pwm_chip(3);
  auto drivers = MakeDrivers();
  EXPECT_EQ(drivers->Open(t0_), ToolStatus::kIoError);
  const std::string error(drivers->last_error());
  EXPECT_THAT(error, HasSubstr((root_ / "class/pwm/pwmchip3").string()));
  EXPECT_THAT(error, HasSubstr("tools.wrist_twist.pwm_chip"));
  EXPECT_FALSE(drivers->state().open);
  EXPECT_FALSE(fs::exists(chip_ / "pwm0")) << "the gripper channel was not released";
}

TEST_F(LinuxToolOutputsTest, FailedWriteIsReportedWithItsPathAndCleanedUp) {
  FakeKernelSysfs::CreateChannel(chip_ / "pwm1");
  fs::remove(chip_ / "pwm1/period");
  fs::create_directory(chip_ / "pwm1/period");  // a write there fails like a refused attribute
  auto drivers = MakeDrivers();
  EXPECT_EQ(drivers->Open(t0_), ToolStatus::kIoError);
  EXPECT_THAT(std::string(drivers->last_error()), HasSubstr((chip_ / "pwm1/period").string()));
  // The gripper's channel is released; the half-started twist channel is disabled.
  EXPECT_THAT(sysfs_.writes, Contains(Pair(kChip + "unexport", "0")));
  EXPECT_EQ(sysfs_.writes.back(), std::make_pair(kChip + "pwm1/enable", std::string("0")));
  EXPECT_FALSE(fs::exists(chip_ / "pwm0"));
  EXPECT_EQ(drivers->SetGripperAngle(90), ToolStatus::kWrongState);
}

TEST_F(LinuxToolOutputsTest, CutterDrivesTheGpioLineAtItsActiveLevel) {
  auto drivers = MakeDrivers();
  {
    ::testing::InSequence order;
    EXPECT_CALL(*line_, SetValue(false)).WillOnce(Return(true));  // Open: off
    EXPECT_CALL(*line_, SetValue(true)).WillOnce(Return(true));
    EXPECT_CALL(*line_, SetValue(false)).WillOnce(Return(true));  // the time limit
  }
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  ASSERT_EQ(drivers->SetCutter(true, t0_), ToolStatus::kOk);
  EXPECT_EQ(drivers->Update(t0_ + std::chrono::seconds(3)), ToolStatus::kCutterTimeLimit);
  ::testing::Mock::VerifyAndClearExpectations(line_);
}

TEST_F(LinuxToolOutputsTest, ActiveLowCutterInvertsTheLine) {
  config_.set_cutter_active_high(false);
  auto drivers = MakeDrivers();
  EXPECT_CALL(*line_, SetValue(true)).Times(::testing::AtLeast(1));
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  EXPECT_CALL(*line_, SetValue(false)).WillOnce(Return(true));
  ASSERT_EQ(drivers->SetCutter(true, t0_), ToolStatus::kOk);
  ::testing::Mock::VerifyAndClearExpectations(line_);
}

TEST_F(LinuxToolOutputsTest, RefusedGpioWriteIsAnIoErrorWithTheLinesText) {
  auto drivers = MakeDrivers();
  ASSERT_EQ(drivers->Open(t0_), ToolStatus::kOk);
  EXPECT_CALL(*line_, SetValue(false)).Times(::testing::AnyNumber());
  EXPECT_CALL(*line_, SetValue(true)).WillOnce(Return(false));
  EXPECT_CALL(*line_, last_error())
      .WillRepeatedly(Return("cannot set GPIO line 17 of /dev/gpiochip0"));
  EXPECT_EQ(drivers->SetCutter(true, t0_), ToolStatus::kIoError);
  EXPECT_THAT(std::string(drivers->last_error()), HasSubstr("GPIO line 17"));
  EXPECT_FALSE(drivers->state().cutter_on);
}

TEST(GpiodOutputLineTest, MissingChipFailsNamingItAndWhatToDo) {
  const std::string chip = "/dev/handpick-no-such-gpiochip9";
  try {
    OpenGpiodOutputLine(chip, 17, false);
    FAIL() << "opened a chip that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr(chip));
    EXPECT_THAT(error.what(), HasSubstr("tools.cutter_gpio_chip"));
    EXPECT_THAT(error.what(), HasSubstr("/dev/gpiochip*"));
  }
}

TEST(GpiodOutputLineTest, LinuxFactoryFailsAtStartUpWithoutTheChip) {
  const std::string chip = "/dev/handpick-test-no-such-gpiochip";
  auto config = config::LoadRobotConfig(std::nullopt).tools();
  config.set_backend("linux");
  config.set_cutter_gpio_chip(chip);
  EXPECT_THROW(
      {
        try {
          MakeToolDrivers(config);
        } catch (const std::runtime_error& error) {
          EXPECT_THAT(error.what(), HasSubstr(chip));
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace handpick::hardware
