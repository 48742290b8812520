// Hand frames from an Ultraleap device through the LeapC API (Gemini 5 / 6 tracking service),
// from the libLeapC.so found at run time (leapc_library.h); in tests the double in
// tests/operator_station/sources/leapc_fake/, opened the same way. LeapC's own types stay inside
// the .cc.
#pragma once

#include <memory>
#include <string>

#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/hand_source_interface.h"

namespace handpick::sources {

struct LeapCSourceOptions {
  HandPreference hand_preference = HandPreference::kPreferRight;
  std::string library_path;  // empty: LeapCLibraryCandidates()
};

// Polls one LeapC connection. Device and service loss are reported once as kDeviceLost and
// then as kNoFrame while LeapC reconnects by itself; a failing poll is kError for good.
// LeapC gives no fingertip velocity, so it is differenced from consecutive tip positions.
class LeapCSource final : public HandSourceInterface {
 public:
  // Opens the library, creates and opens the connection; throws LeapCLibraryError when the
  // library is missing, std::runtime_error when LeapC refuses.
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
