#include "operator_station/sources/hand_recorder.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "operator_station/sources/leap_json_encoder.h"

namespace handpick::sources {

HandRecorder::HandRecorder(const std::filesystem::path& path, std::string_view name) : path_(path) {
  const bool compress = path.extension() == ".gz";
  file_ = gzopen(path.c_str(), compress ? "wb6" : "wT");
  if (file_ == nullptr) {
    throw std::runtime_error("hand recorder: cannot create " + path.string() + " (" +
                             std::strerror(errno) +
                             "): check the directory exists and is writable");
  }
  if (!WriteLine(EncodeLeapJsonHeader(name))) throw std::runtime_error(error_);
}

HandRecorder::~HandRecorder() { Close(); }

bool HandRecorder::Write(const hand::HandFrame& frame, const LeapServiceGestures* gestures) {
  if (!WriteLine(EncodeLeapJsonFrame(frame, gestures))) return false;
  ++frames_written_;
  return true;
}

bool HandRecorder::WriteLine(const std::string& line) {
  if (file_ == nullptr) {
    error_ = "hand recorder: " + path_.string() + " is already closed";
    return false;
  }
  const auto size = static_cast<unsigned>(line.size());
  if (gzwrite(file_, line.data(), size) != static_cast<int>(size) || gzputc(file_, '\n') != '\n') {
    int errnum = Z_OK;
    error_ = "hand recorder: writing " + path_.string() + " failed (" + gzerror(file_, &errnum) +
             "): is the disk full?";
    return false;
  }
  return true;
}

bool HandRecorder::Close() {
  if (file_ == nullptr) return error_.empty();
  const int result = gzclose(file_);
  file_ = nullptr;
  if (result != Z_OK) {
    error_ = "hand recorder: closing " + path_.string() + " failed (zlib code " +
             std::to_string(result) + "): the file may be incomplete";
    return false;
  }
  return true;
}

SourceStatus RecordFrames(HandSourceInterface& source, HandRecorder& recorder,
                          std::uint64_t max_frames,
                          const std::function<const LeapServiceGestures*()>& gestures) {
  hand::HandFrame frame;
  while (recorder.frames_written() < max_frames) {
    const SourceStatus status = source.Next(&frame, std::chrono::milliseconds(100));
    if (status == SourceStatus::kNoFrame || status == SourceStatus::kDeviceLost) continue;
    if (status != SourceStatus::kFrame) return status;
    if (!recorder.Write(frame, gestures ? gestures() : nullptr)) return SourceStatus::kError;
  }
  return SourceStatus::kFrame;
}

}  // namespace handpick::sources
