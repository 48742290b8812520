// Records hand frames from any source to a Leap v6 JSON-lines file (gzip when the name ends
// in ".gz") that RecordingSource plays back.
#pragma once

#include <zlib.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/leap_service_gestures.h"

namespace handpick::sources {

class HandRecorder {
 public:
  // Creates `path` and writes the version header naming the recording `name`; throws
  // std::runtime_error when the file cannot be created.
  HandRecorder(const std::filesystem::path& path, std::string_view name);
  ~HandRecorder();
  HandRecorder(const HandRecorder&) = delete;
  HandRecorder& operator=(const HandRecorder&) = delete;

  // Appends one frame (and the service gestures that came with it, if any); false when the
  // write failed, see error().
  bool Write(const hand::HandFrame& frame, const LeapServiceGestures* gestures = nullptr);
  // Flushes and closes the file; false when that failed. Called by the destructor too.
  bool Close();

  std::uint64_t frames_written() const { return frames_written_; }
  const std::string& error() const { return error_; }

 private:
  bool WriteLine(const std::string& line);

  std::filesystem::path path_;
  gzFile file_ = nullptr;
  std::uint64_t frames_written_ = 0;
  std::string error_;
};

// Copies frames from `source` to `recorder` until the source ends or fails, `max_frames` are
// written, or a write fails; `gestures` (may be empty) gives the gestures of the frame just
// taken. Returns the status that ended the copy (kFrame when max_frames was reached, kError
// for a write failure).
SourceStatus RecordFrames(HandSourceInterface& source, HandRecorder& recorder,
                          std::uint64_t max_frames,
                          const std::function<const LeapServiceGestures*()>& gestures = {});

}  // namespace handpick::sources
