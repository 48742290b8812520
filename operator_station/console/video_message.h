// The camera-video messages between a console page and its server, over the page's WebSocket
// ({"type":"video","kind":"join"}, "answer" with "sdp", "ice" with "candidate" and "mline",
// "leave"), and the server's ones to the page ("offer", "ice", "leave" with "reason").
// Parsing is pure and total: a malformed message becomes an error text, never an exception.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "handpick_camera_signal.h"

namespace handpick::console {

// Longest ICE candidate line a page may send, bytes (real ones are under 200).
inline constexpr std::size_t kMaxCandidateLength = 1024;

// One message of a page about its video: join, answer (text = SDP), ice (text = candidate,
// mline), leave.
struct VideoMessage {
  handpick_CameraSignalKind kind = handpick_SIGNAL_JOIN;
  std::string text;
  std::uint16_t mline_index = 0;
};

// nullopt when `text` is not a video message at all (another type: a command); else the
// message or what is wrong with it.
std::optional<std::variant<VideoMessage, std::string>> ParseVideoMessage(std::string_view text);

// The camera's signal for the page, as one line of JSON ({"type":"video","kind":"offer",...}).
std::string VideoJsonForPage(handpick_CameraSignalKind kind, std::string_view text,
                             std::uint16_t mline_index);

}  // namespace handpick::console
