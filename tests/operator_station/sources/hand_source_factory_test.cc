// The factory: each source name builds the right source from the shipped defaults, and an
// unusable configuration is refused with a message that says what to do.
#include "operator_station/sources/hand_source_factory.h"

#include <gtest/gtest.h>

#include "operator_station/sources/leap_service_source.h"
#include "operator_station/sources/leapc_library.h"
#include "operator_station/sources/recording_source.h"
#include "operator_station/sources/scripted_operator.h"
#include "tests/operator_station/sources/leap_test_data.h"

namespace handpick::sources {
namespace {

config::HandPipelineConfig Defaults() { return config::LoadOperatorConfig(std::nullopt).hand(); }

std::string ErrorOf(const config::HandPipelineConfig& config) {
  try {
    MakeHandSource(config);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

TEST(HandSourceFactoryTest, DefaultsBuildTheScriptedOperatorWithTheSeedsFigures) {
  const config::HandPipelineConfig config = Defaults();
  EXPECT_TRUE(CheckHandSourceConfig(config.source()).empty());
  auto source = MakeHandSource(config);
  auto* scripted = dynamic_cast<ScriptedOperator*>(source.get());
  ASSERT_NE(scripted, nullptr);
  EXPECT_EQ(scripted->fruits_mm().size(), 6u);
  EXPECT_NE(source->Describe().find("scripted operator (seed 1"), std::string::npos);
  const ScriptedOperatorOptions options =
      ScriptedOptionsFromConfig(config.source(), config.mapping().box());
  EXPECT_DOUBLE_EQ(options.frame_rate_hz, 110);
  EXPECT_DOUBLE_EQ(options.static_range_mm.x(), 2.0);
  EXPECT_DOUBLE_EQ(options.static_range_mm.y(), 1.9);
  EXPECT_DOUBLE_EQ(options.static_range_mm.z(), 1.4);
  EXPECT_DOUBLE_EQ(options.region_size_mm.x(), 235 * 0.8);
  EXPECT_DOUBLE_EQ(options.region_center_mm.y(), 200);
  EXPECT_TRUE(options.realtime);
}

TEST(HandSourceFactoryTest, ConfiguredFruitsAreVisitedInOrder) {
  config::HandPipelineConfig config = Defaults();
  auto* fruit = config.mutable_source()->mutable_scripted()->add_fruit();
  fruit->set_x_mm(-40);
  fruit->set_y_mm(180);
  fruit->set_z_mm(25);
  auto source = MakeHandSource(config);
  auto* scripted = dynamic_cast<ScriptedOperator*>(source.get());
  ASSERT_NE(scripted, nullptr);
  ASSERT_EQ(scripted->fruits_mm().size(), 1u);
  EXPECT_EQ(scripted->fruits_mm()[0], Eigen::Vector3d(-40, 180, 25));
}

TEST(HandSourceFactoryTest, RecordingPathBuildsARecordingSource) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(wave, "wave");
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source(wave.string());
  config.mutable_source()->set_realtime(false);
  auto source = MakeHandSource(config);
  ASSERT_NE(dynamic_cast<RecordingSource*>(source.get()), nullptr);
  hand::HandFrame frame;
  EXPECT_EQ(source->Next(&frame, std::chrono::seconds(1)), SourceStatus::kFrame);
}

TEST(HandSourceFactoryTest, MissingFileIsAConfigErrorNamingFieldAndPath) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source("/nonexistent/hand.ndjson.gz");
  const std::string error = ErrorOf(config);
  EXPECT_NE(error.find("hand.source.source"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/hand.ndjson.gz"), std::string::npos) << error;
  EXPECT_NE(error.find("scripted"), std::string::npos) << error;
}

TEST(HandSourceFactoryTest, LeapcIsInEveryBuildAndAMissingLibrarySaysWhereToGetIt) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source("leapc");
  EXPECT_TRUE(CheckHandSourceConfig(config.source()).empty());
  config.mutable_source()->set_leapc_library("/nonexistent/libLeapC.so");
  try {
    MakeHandSource(config);
    FAIL() << "expected LeapCLibraryError";
  } catch (const LeapCLibraryError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/libLeapC.so"), std::string::npos)
        << e.what();
  }
}

// This test program does not load the LeapC double, so the search is the one a station makes.
TEST(HandSourceFactoryTest, WithoutALeapcLibraryPathEveryUsualPlaceIsTried) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source("leapc");
  try {
    const auto source = MakeHandSource(config);
    GTEST_SKIP() << "this machine has LeapC installed: " << source->Describe();
  } catch (const LeapCLibraryError& e) {
    const std::string what = e.what();
    for (const std::string& candidate : LeapCLibraryCandidates()) {
      EXPECT_NE(what.find(candidate), std::string::npos) << candidate << " not tried: " << what;
    }
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "a LeapC library is installed but its service refused: " << e.what();
  }
}

// No service needs to listen: the source retries until one does.
TEST(HandSourceFactoryTest, AWebSocketUrlBuildsTheLeapServiceSource) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source("ws://127.0.0.1:1");
  EXPECT_TRUE(CheckHandSourceConfig(config.source()).empty());
  const auto source = MakeHandSource(config);
  ASSERT_NE(dynamic_cast<LeapServiceSource*>(source.get()), nullptr);
  EXPECT_NE(source->Describe().find("Leap service ws://127.0.0.1:1/v6.json"), std::string::npos)
      << source->Describe();
}

TEST(HandSourceFactoryTest, ABadServiceUrlIsRefusedSayingWhatIsWrong) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_source("ws://127.0.0.1:99999/v6.json");
  const std::string error = ErrorOf(config);
  EXPECT_NE(error.find("hand.source.source"), std::string::npos) << error;
  EXPECT_NE(error.find("1 to 65535"), std::string::npos) << error;
}

TEST(HandSourceFactoryTest, UnspecifiedHandPreferenceIsRefused) {
  config::HandPipelineConfig config = Defaults();
  config.mutable_source()->set_hand_preference(config::HAND_PREFERENCE_UNSPECIFIED);
  const auto issues = CheckHandSourceConfig(config.source());
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "hand.source.hand_preference");
}

}  // namespace
}  // namespace handpick::sources
