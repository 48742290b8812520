// Hand frames from an Ultraleap device through the LeapC API (Gemini / v5 tracking service).
// Built against the real SDK when CMake finds it, and in CI against the test double in
// tests/sources/leapc_fake/. LeapC's own types stay inside leapc_source.cc.
#pragma once

#include <memory>
#include <string>

#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/hand_source_interface.h"

namespace handpick::sources {

struct LeapCSourceOptions {
  HandPreference hand_preference = HandPreference::kPreferRight;
};

// Polls one LeapC connection. Device and service loss are reported once as kDeviceLost and
// then as kNoFrame while LeapC reconnects by itself; a failing poll is kError for good.
// LeapC gives no fingertip velocity, so it is differenced from consecutive tip positions.
class LeapCSource final : public HandSourceInterface {
 public:
  // Creates and opens the connection; throws std::runtime_error if LeapC refuses.
  explicit LeapCSource(LeapCSourceOptions options);
  ~LeapCSource() override;
  LeapCSource(const LeapCSource&) = delete;
  LeapCSource& operator=(const LeapCSource&) = delete;

  SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) override;
  SourceHealth Health() const override { return health_; }
  std::string Describe() const override;

 private:
  struct Connection;  // the LEAP_CONNECTION and per-finger history, defined in the .cc

  std::unique_ptr<Connection> connection_;
  SourceHealth health_;
};

}  // namespace handpick::sources
