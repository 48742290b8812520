// Building the CameraSignal samples of the camera's WebRTC signalling
// (idl/handpick_camera_signal.idl), shared by the camera and the consoles that relay for their
// pages. Pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "handpick_camera_signal.h"

namespace handpick::wire {

// Longest SDP or candidate text one signal carries, bytes.
inline constexpr std::size_t kMaxSignalText = sizeof(handpick_CameraSignal::text) - 1;

// The fields of one signal besides its robot and wire version.
struct CameraSignalFields {
  std::uint64_t viewer_id = 0;
  std::uint64_t seq = 0;
  bool from_camera = false;
  handpick_CameraSignalKind kind = handpick_SIGNAL_JOIN;
  std::uint16_t mline_index = 0;
  std::int64_t time_us = 0;
  std::string_view text;
};

// The sample, or nullopt when the text does not fit (an SDP of more than kMaxSignalText bytes)
// or the robot id is too long.
std::optional<handpick_CameraSignal> MakeCameraSignal(std::string_view robot_id,
                                                      const CameraSignalFields& fields);

}  // namespace handpick::wire
