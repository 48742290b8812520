#include "operator_station/console/video_message.h"

#include <nlohmann/json.hpp>

#include "shared/wire/camera_signal.h"
#include "shared/wire/sample_json.h"

namespace handpick::console {
namespace {

using nlohmann::json;

// `video` with the string member `name` of `message` (at most `limit` bytes), or what is wrong.
std::variant<VideoMessage, std::string> WithText(VideoMessage video, const json& message,
                                                 const char* name, std::size_t limit) {
  const auto it = message.find(name);
  if (it == message.end() || !it->is_string() || it->get_ref<const std::string&>().size() > limit)
    return std::string("\"") + name + "\" must be a string of at most " + std::to_string(limit) +
           " bytes";
  video.text = it->get<std::string>();
  return video;
}

}  // namespace

std::optional<std::variant<VideoMessage, std::string>> ParseVideoMessage(std::string_view text) {
  const json message = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded() || !message.is_object() || message.value("type", json()) != "video")
    return std::nullopt;
  const std::string kind = message.value("kind", json()).is_string() ? message["kind"] : "";
  if (kind == "join") return VideoMessage{handpick_SIGNAL_JOIN, "", 0};
  if (kind == "leave") return VideoMessage{handpick_SIGNAL_LEAVE, "", 0};
  if (kind == "answer")
    return WithText({handpick_SIGNAL_ANSWER, "", 0}, message, "sdp", wire::kMaxSignalText);
  if (kind == "ice") {
    const json mline = message.contains("mline") ? message["mline"] : json(0u);
    if (!mline.is_number_unsigned() || mline.get<std::uint64_t>() > 63)
      return std::string("\"mline\" must be an m-line index from 0 to 63");
    return WithText({handpick_SIGNAL_ICE, "", mline.get<std::uint16_t>()}, message, "candidate",
                    kMaxCandidateLength);
  }
  return std::string("video \"kind\" must be join, answer, ice or leave");
}

std::string VideoJsonForPage(handpick_CameraSignalKind kind, std::string_view text,
                             std::uint16_t mline_index) {
  json message = {{"type", "video"}};
  switch (kind) {
    case handpick_SIGNAL_OFFER:
      message.update({{"kind", "offer"}, {"sdp", text}});
      break;
    case handpick_SIGNAL_ICE:
      message.update({{"kind", "ice"}, {"candidate", text}, {"mline", mline_index}});
      break;
    default:
      message.update({{"kind", "leave"}, {"reason", text}});
      break;
  }
  return wire::ToJsonLine(message);
}

}  // namespace handpick::console
