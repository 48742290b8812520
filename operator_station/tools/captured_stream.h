// A hand source read to its end into memory, with what the evaluation needs beside the frames:
// the Leap service's keyTap times of a recording, the scripted operator's truth and labels.
// Offline tools capture once and run many pipeline configurations over the same frames.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "operator_station/sources/hand_selection.h"
#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/scripted_operator.h"
#include "operator_station/sources/scripted_operator_options.h"
#include "shared/hand/hand_frame.h"

namespace handpick::tools {

struct CapturedStream {
  std::string name;  // the recording's file name, or "scripted seed S @ F fps"
  std::vector<hand::HandFrame> frames;
  // Recordings: when the service reported each distinct keyTap (source time, µs).
  std::vector<std::int64_t> service_key_taps_us;
  // Scripted operator: the truth of each frame (same size as frames) and the labelled events
  // with their times converted to frame timestamps (one pass, no loop).
  std::vector<sources::ScriptedTruth> truth;
  std::vector<sources::ScriptedEvent> events;
  double nominal_frame_rate_hz = 0;  // scripted: the configured rate; recordings: measured
  sources::SourceHealth health;      // the source's health at its end
  bool ended_cleanly = false;        // false when the source stopped with kError
};

// Reads the recording at `path` as fast as possible. Throws std::runtime_error when the file
// cannot be opened; a read error midway ends the capture with ended_cleanly = false.
CapturedStream CaptureRecording(
    const std::filesystem::path& path,
    sources::HandPreference preference = sources::HandPreference::kPreferRight);

// Runs one pass of the scripted operator with `options` (realtime and loop are forced off).
CapturedStream CaptureScripted(sources::ScriptedOperatorOptions options);

}  // namespace handpick::tools
