#include "operator_station/sources/leap_service_reader.h"

#include <nlohmann/json.hpp>

namespace handpick::sources {
namespace {

using nlohmann::json;

// The boolean `key` of `object`, or `fallback` when absent or not a boolean.
bool BoolOr(const json& object, const char* key, bool fallback) {
  const auto it = object.find(key);
  return it != object.end() && it->is_boolean() ? it->get<bool>() : fallback;
}

}  // namespace

LeapServiceReader::Kind LeapServiceReader::Read(std::string_view message, hand::HandFrame* frame,
                                                LeapServiceGestures* gestures) {
  const json parsed = json::parse(message, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded() || !parsed.is_object()) {
    error_ = "not a JSON object (a malformed or truncated message)";
    return Kind::kMalformed;
  }
  if (const auto event = parsed.find("event"); event != parsed.end()) return ReadEvent(*event);
  switch (decoder_.DecodeParsed(parsed, frame, gestures)) {
    case LeapJsonDecoder::Result::kFrame:
      return Kind::kFrame;
    case LeapJsonDecoder::Result::kHeader: {
      const auto version = parsed.find("serviceVersion");
      service_version_ = version != parsed.end() && version->is_string()
                             ? version->get<std::string>().substr(0, 64)
                             : std::string();
      return Kind::kVersion;
    }
    case LeapJsonDecoder::Result::kUnsupported:
      error_ = decoder_.error();
      return Kind::kUnsupported;
    case LeapJsonDecoder::Result::kMalformed:
      break;
  }
  error_ = decoder_.error();
  return Kind::kMalformed;
}

void LeapServiceReader::Reset() {
  decoder_.Reset();
  device_ = {};
  service_version_.clear();
}

LeapServiceReader::Kind LeapServiceReader::ReadEvent(const json& event) {
  const auto type = event.is_object() ? event.find("type") : event.end();
  if (!event.is_object() || type == event.end() || !type->is_string()) {
    error_ = "\"event\" without a \"type\" name";
    return Kind::kMalformed;
  }
  const auto& name = type->get_ref<const std::string&>();
  if (name != "deviceEvent" && name != "deviceConnect") return Kind::kIgnored;
  const auto state = event.find("state");
  if (state == event.end()) {
    error_ = "device event without a \"state\"";
    return Kind::kMalformed;
  }
  return ReadDeviceState(*state);
}

// The v6 services send {"attached":..,"streaming":..}; older ones a boolean: connected or not.
LeapServiceReader::Kind LeapServiceReader::ReadDeviceState(const json& state) {
  if (state.is_boolean()) {
    device_ = {state.get<bool>(), state.get<bool>()};
    return Kind::kDevice;
  }
  if (!state.is_object() || !state.contains("attached")) {
    error_ = "device event whose \"state\" is neither a boolean nor an object with \"attached\"";
    return Kind::kMalformed;
  }
  device_.attached = BoolOr(state, "attached", false);
  device_.streaming = device_.attached && BoolOr(state, "streaming", device_.attached);
  return Kind::kDevice;
}

std::string_view ToString(LeapServiceReader::Kind kind) {
  switch (kind) {
    case LeapServiceReader::Kind::kVersion:
      return "version";
    case LeapServiceReader::Kind::kDevice:
      return "device";
    case LeapServiceReader::Kind::kFrame:
      return "frame";
    case LeapServiceReader::Kind::kIgnored:
      return "ignored";
    case LeapServiceReader::Kind::kMalformed:
      return "malformed";
    case LeapServiceReader::Kind::kUnsupported:
      return "unsupported";
  }
  return "unknown";
}

}  // namespace handpick::sources
