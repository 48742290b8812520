#include "operator_station/tools/captured_stream.h"

#include <algorithm>
#include <set>

#include "operator_station/sources/recording_source.h"

namespace handpick::tools {
namespace {

constexpr std::chrono::microseconds kNoWait{0};

// Frames per second over the whole capture (0 with fewer than two frames).
double MeasuredRateHz(const std::vector<hand::HandFrame>& frames) {
  if (frames.size() < 2) return 0;
  const double span_s =
      static_cast<double>(frames.back().timestamp_us - frames.front().timestamp_us) * 1e-6;
  return span_s > 0 ? static_cast<double>(frames.size() - 1) / span_s : 0;
}

// Appends the service's keyTaps of the frame just delivered, each id once.
void CollectKeyTaps(const sources::LeapServiceGestures& gestures, std::int64_t timestamp_us,
                    std::set<std::int32_t>* seen_ids, std::vector<std::int64_t>* taps_us) {
  for (std::size_t i = 0; i < gestures.count; ++i) {
    const sources::LeapServiceGesture& g = gestures.items[i];
    if (g.type != sources::LeapGestureType::kKeyTap) continue;
    if (seen_ids->insert(g.id).second) taps_us->push_back(timestamp_us);
  }
}

}  // namespace

CapturedStream CaptureRecording(const std::filesystem::path& path,
                                sources::HandPreference preference) {
  sources::RecordingSource source({path, preference, /*realtime=*/false, /*loop=*/false});
  CapturedStream capture;
  capture.name = path.filename().string();
  std::set<std::int32_t> key_tap_ids;
  hand::HandFrame frame;
  sources::SourceStatus status;
  while ((status = source.Next(&frame, kNoWait)) != sources::SourceStatus::kEnd &&
         status != sources::SourceStatus::kError) {
    if (status != sources::SourceStatus::kFrame) continue;
    capture.frames.push_back(frame);
    CollectKeyTaps(source.service_gestures(), frame.timestamp_us, &key_tap_ids,
                   &capture.service_key_taps_us);
  }
  capture.ended_cleanly = status == sources::SourceStatus::kEnd;
  capture.health = source.Health();
  capture.nominal_frame_rate_hz = MeasuredRateHz(capture.frames);
  return capture;
}

CapturedStream CaptureScripted(sources::ScriptedOperatorOptions options) {
  options.realtime = false;
  options.loop = false;
  sources::ScriptedOperator source(options);
  CapturedStream capture;
  capture.name = "scripted seed " + std::to_string(options.seed) + " @ " +
                 std::to_string(static_cast<int>(std::lround(options.frame_rate_hz))) + " fps";
  capture.events = source.events();  // one pass: script time equals frame time
  capture.nominal_frame_rate_hz = options.frame_rate_hz;
  hand::HandFrame frame;
  sources::SourceStatus status;
  while ((status = source.Next(&frame, kNoWait)) == sources::SourceStatus::kFrame) {
    capture.frames.push_back(frame);
    capture.truth.push_back(source.truth());
  }
  capture.ended_cleanly = status == sources::SourceStatus::kEnd;
  capture.health = source.Health();
  return capture;
}

}  // namespace handpick::tools
