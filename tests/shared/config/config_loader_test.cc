// Loading and validation of configuration files: defaults, merging, and every error path.
#include "shared/config/config_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace handpick::config {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class ConfigLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("handpick-config-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& text) {
    const auto path = dir_ / "config.pbtxt";
    std::ofstream(path) << text;
    return path;
  }

  // The message of the ConfigError thrown by loading `text` with `load`.
  template <class Load>
  std::string ErrorOf(Load load, const std::string& text) {
    try {
      load(Write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a ConfigError for:\n" << text;
    return "";
  }
  std::string RobotError(const std::string& text) {
    return ErrorOf([](const auto& path) { return LoadRobotConfig(path); }, text);
  }
  std::string OperatorError(const std::string& text) {
    return ErrorOf([](const auto& path) { return LoadOperatorConfig(path); }, text);
  }

  std::filesystem::path dir_;
};

TEST_F(ConfigLoaderTest, NoFileGivesTheSeedArmOnSimulatedHardware) {
  const RobotConfig config = LoadRobotConfig(std::nullopt);
  EXPECT_EQ(config.robot_id(), "arm1");
  EXPECT_DOUBLE_EQ(config.arm().waist().d_m(), 0.053);
  EXPECT_DOUBLE_EQ(config.arm().shoulder().a_m(), 0.200);
  EXPECT_DOUBLE_EQ(config.arm().elbow().a_m(), 0.179);
  EXPECT_DOUBLE_EQ(config.arm().wrist_pitch().a_m(), 0.140);
  EXPECT_DOUBLE_EQ(config.arm().waist().alpha_deg(), 90);
  EXPECT_DOUBLE_EQ(config.arm().elbow().min_deg(), -150);
  EXPECT_EQ(config.servo_bus().backend(), "sim");
  EXPECT_DOUBLE_EQ(config.control().loop_rate_hz(), 100);
}

TEST_F(ConfigLoaderTest, NoFileGivesTheScriptedOperatorAndSeedMapping) {
  const OperatorConfig config = LoadOperatorConfig(std::nullopt);
  EXPECT_EQ(config.hand().source().source(), "scripted");
  EXPECT_DOUBLE_EQ(config.hand().mapping().box().center_y_mm(), 200);
  EXPECT_DOUBLE_EQ(config.hand().mapping().workspace().waist_left_deg(), 150);
  EXPECT_DOUBLE_EQ(config.hand().mapping().workspace().min_radius_m(), 0.24);
}

TEST_F(ConfigLoaderTest, FileOverridesOnlyTheFieldsItSets) {
  const RobotConfig config = LoadRobotConfig(Write("arm { elbow { min_deg: -140 } }\n"));
  EXPECT_DOUBLE_EQ(config.arm().elbow().min_deg(), -140);
  EXPECT_DOUBLE_EQ(config.arm().elbow().max_deg(), 0);
  EXPECT_DOUBLE_EQ(config.arm().elbow().a_m(), 0.179);
}

TEST_F(ConfigLoaderTest, UnknownFieldIsRefusedWithFileLineAndName) {
  const std::string error = RobotError("robot_id: \"a\"\narm {\n  elbo { min_deg: 1 }\n}\n");
  EXPECT_THAT(error, AllOf(HasSubstr("config.pbtxt:3:"), HasSubstr("elbo")));
}

TEST_F(ConfigLoaderTest, OutOfRangeValueNamesFieldLineAndBound) {
  const std::string error = RobotError("control {\n  loop_rate_hz: -5\n}\n");
  EXPECT_THAT(error, AllOf(HasSubstr("config.pbtxt:2:"), HasSubstr("control.loop_rate_hz"),
                           HasSubstr("-5"), HasSubstr("greater than 0")));
}

TEST_F(ConfigLoaderTest, MinAboveMaxIsRefused) {
  const std::string error = RobotError("arm { shoulder { min_deg: 90 max_deg: 10 } }\n");
  EXPECT_THAT(error, AllOf(HasSubstr("arm.shoulder.min_deg"), HasSubstr("arm.shoulder.max_deg")));
}

TEST_F(ConfigLoaderTest, BringUpAndEngageSettingsOutsideTheirBoundsAreEachNamed) {
  const std::string error = RobotError(
      "servo_bus { bring_up_retries: 500 reading_speed_margin: 0.5 }\n"
      "motion { engage_distance_deg: 0 engage_speed_scale: 1.5 }\n");
  EXPECT_THAT(error, AllOf(HasSubstr("config.pbtxt:1:"), HasSubstr("servo_bus.bring_up_retries"),
                           HasSubstr("servo_bus.reading_speed_margin"),
                           HasSubstr("config.pbtxt:2:"), HasSubstr("motion.engage_distance_deg"),
                           HasSubstr("motion.engage_speed_scale")));
}

TEST_F(ConfigLoaderTest, NotANumberIsRefused) {
  const std::string error = RobotError("arm { correctness_tolerance_m: nan }\n");
  EXPECT_THAT(error, AllOf(HasSubstr("arm.correctness_tolerance_m"), HasSubstr("not a finite")));
}

TEST_F(ConfigLoaderTest, VideoHasNoIceServerByDefaultAndTakesStunAndTurn) {
  EXPECT_FALSE(LoadOperatorConfig(std::nullopt).webrtc().has_turn());
  EXPECT_EQ(LoadOperatorConfig(std::nullopt).webrtc().stun_url(), "");
  const OperatorConfig config = LoadOperatorConfig(
      Write("webrtc {\n  stun_url: \"stun:stun.example.org:3478\"\n  turn { url: "
            "\"turn:10.0.0.2:3478?transport=udp\" username: \"pi\" credential: \"s3cret\" }\n}\n"));
  EXPECT_EQ(config.webrtc().turn().username(), "pi");
}

TEST_F(ConfigLoaderTest, MalformedStunUrlIsRefusedWithLineAndExample) {
  const std::string error = OperatorError("webrtc {\n  stun_url: \"http://stun.example.org\"\n}\n");
  EXPECT_THAT(error, AllOf(HasSubstr("config.pbtxt:2:"), HasSubstr("webrtc.stun_url"),
                           HasSubstr("'http://stun.example.org'"), HasSubstr("stun:HOST[:PORT]")));
}

TEST_F(ConfigLoaderTest, TurnWithoutCredentialsIsRefused) {
  const std::string error = OperatorError("webrtc { turn { url: \"turn:relay.lan\" } }\n");
  EXPECT_THAT(error, AllOf(HasSubstr("webrtc.turn.url"), HasSubstr("needs webrtc.turn.username"),
                           HasSubstr("needs webrtc.turn.credential")));
}

TEST_F(ConfigLoaderTest, TheCameraTakesTheSameCheckedWebRtcBlock) {
  EXPECT_EQ(LoadCameraConfig(std::nullopt).webrtc().max_viewers(), 8);
  const CameraConfig config = LoadCameraConfig(
      Write("webrtc { stun_url: \"stun:stun.example.org:3478\" max_viewers: 2 }\n"));
  EXPECT_EQ(config.webrtc().stun_url(), "stun:stun.example.org:3478");
  EXPECT_EQ(config.webrtc().max_viewers(), 2);
  const std::string error =
      ErrorOf([](const auto& path) { return LoadCameraConfig(path); },
              "webrtc {\n  turn { url: \"turn:relay.lan\" }\n  max_viewers: 0\n}\n");
  EXPECT_THAT(error, AllOf(HasSubstr("webrtc.turn.url"), HasSubstr("needs webrtc.turn.username"),
                           HasSubstr("webrtc.max_viewers")));
}

TEST_F(ConfigLoaderTest, EveryViolationIsReportedAtOnce) {
  try {
    LoadRobotConfig(
        Write("control { loop_rate_hz: 0 joint_state_rate_hz: -1 }\n"
              "servo_bus { baud: 10 }\n"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.issues().size(), 3u) << e.what();
  }
}

TEST_F(ConfigLoaderTest, SyntaxErrorGivesLineAndColumn) {
  const std::string error = RobotError("control {\n  loop_rate_hz 100\n");
  EXPECT_THAT(error, HasSubstr("config.pbtxt:"));
}

TEST_F(ConfigLoaderTest, DuplicateSingularFieldIsRefused) {
  const std::string error = RobotError("robot_id: \"a\"\nrobot_id: \"b\"\n");
  EXPECT_THAT(error, HasSubstr("robot_id"));
}

TEST_F(ConfigLoaderTest, MissingFileSaysWhatToCheck) {
  try {
    LoadRobotConfig(dir_ / "absent.pbtxt");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("absent.pbtxt"), HasSubstr("cannot open")));
  }
}

TEST_F(ConfigLoaderTest, PrintedConfigParsesBackToTheSameMessage) {
  const RobotConfig config = LoadRobotConfig(std::nullopt);
  const RobotConfig reloaded = LoadRobotConfig(Write(ToText(config)));
  EXPECT_EQ(reloaded.SerializeAsString(), config.SerializeAsString());
}

// Every config file shipped under deploy/config loads and validates.
TEST(ShippedConfigs, EveryShippedFileLoads) {
  const char* source_dir = std::getenv("HANDPICK_SOURCE_DIR");
  ASSERT_NE(source_dir, nullptr) << "run through ctest, which sets HANDPICK_SOURCE_DIR";
  int loaded = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(source_dir) / "deploy/config")) {
    if (entry.path().extension() != ".pbtxt") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(entry.path().string());
    if (name.rfind("operator", 0) == 0) {
      EXPECT_NO_THROW(LoadOperatorConfig(entry.path()));
    } else if (name.rfind("robot", 0) == 0) {
      EXPECT_NO_THROW(LoadRobotConfig(entry.path()));
    } else if (name.rfind("camera", 0) == 0) {
      EXPECT_NO_THROW(LoadCameraConfig(entry.path()));
    } else {
      ADD_FAILURE() << "shipped config files start with robot, operator or camera: " << name;
    }
    ++loaded;
  }
  EXPECT_GE(loaded, 2);
}

// A program's own check (LoadRobotConfig's second argument) names fields by path; the loader
// points each at the file and at the line where the field was written.
TEST_F(ConfigLoaderTest, SemanticCheckIssuesGetFileLineAndColumn) {
  const auto path = Write("robot_id: \"arm7\"\nservo_bus {\n  elbow {\n    id: 9\n  }\n}\n");
  const RobotConfigCheck check = [](const RobotConfig& config) {
    std::vector<ConfigIssue> issues;
    if (config.servo_bus().elbow().id() == 9)
      issues.push_back({"", 0, 0, "servo_bus.elbow.id", "nine"});
    issues.push_back({"", 0, 0, "servo_bus.waist.id", "only in the defaults"});
    return issues;
  };
  try {
    LoadRobotConfig(path, check);
    FAIL() << "the check's issues were ignored";
  } catch (const ConfigError& error) {
    ASSERT_EQ(error.issues().size(), 2u);
    EXPECT_EQ(error.issues()[0].ToString(), path.string() + ":4:5: servo_bus.elbow.id: nine");
    EXPECT_EQ(error.issues()[1].ToString(),
              path.string() + ": servo_bus.waist.id: only in the defaults");
  }
  EXPECT_EQ(LoadRobotConfig(path, [](const RobotConfig&) { return std::vector<ConfigIssue>{}; })
                .robot_id(),
            "arm7");
}

TEST_F(ConfigLoaderTest, SemanticCheckRunsOnlyAfterTheSchemaPasses) {
  const auto path = Write("servo_bus { baud: 1 }\n");
  bool called = false;
  EXPECT_THROW(LoadRobotConfig(path,
                               [&](const RobotConfig&) {
                                 called = true;
                                 return std::vector<ConfigIssue>{};
                               }),
               ConfigError);
  EXPECT_FALSE(called);
}

}  // namespace
}  // namespace handpick::config
