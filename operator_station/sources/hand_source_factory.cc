#include "operator_station/sources/hand_source_factory.h"

#include <filesystem>

#include "operator_station/sources/leap_service_source.h"
#include "operator_station/sources/leapc_source.h"
#include "operator_station/sources/mcap_source.h"
#include "operator_station/sources/recording_source.h"
#include "operator_station/sources/scripted_operator.h"

namespace handpick::sources {
namespace {

std::unique_ptr<HandSourceInterface> MakeLeapServiceSource(const config::HandSourceConfig& config) {
  std::string error;
  LeapServiceSourceOptions options;
  options.url = *ParseLeapServiceUrl(config.source(), &error);  // checked by the caller
  options.hand_preference = HandPreferenceOf(config);
  return std::make_unique<LeapServiceSource>(std::move(options));
}

}  // namespace

std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandSourceConfig& config,
                                                    const config::InteractionBoxConfig& box) {
  if (auto issues = CheckHandSourceConfig(config); !issues.empty()) {
    throw config::ConfigError(std::move(issues));
  }
  if (config.source() == "scripted") {
    return std::make_unique<ScriptedOperator>(ScriptedOptionsFromConfig(config, box));
  }
  if (config.source() == "leapc") {
    return std::make_unique<LeapCSource>(
        LeapCSourceOptions{HandPreferenceOf(config), config.leapc_library()});
  }
  if (IsLeapServiceUrl(config.source())) return MakeLeapServiceSource(config);
  if (std::filesystem::path(config.source()).extension() == ".mcap") {
    return std::make_unique<McapSource>(McapSourceOptions{
        config.source(),
        HandPreferenceOf(config) == HandPreference::kPreferLeft ? hand::HandSide::kLeft
                                                                : hand::HandSide::kRight,
        config.realtime(), config.loop()});
  }
  return std::make_unique<RecordingSource>(RecordingSourceOptions{
      config.source(), HandPreferenceOf(config), config.realtime(), config.loop()});
}

std::unique_ptr<HandSourceInterface> MakeHandSource(const config::HandPipelineConfig& config) {
  return MakeHandSource(config.source(), config.mapping().box());
}

}  // namespace handpick::sources
