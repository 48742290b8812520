#include "operator_station/sources/leap_json_decoder.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace handpick::sources {
namespace {

using nlohmann::json;

// Writes a finite number field of `object` to `out`; false when missing or not finite.
bool ReadNumber(const json& object, const char* key, double* out) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return false;
  const double value = it->get<double>();
  if (!std::isfinite(value)) return false;
  *out = value;
  return true;
}

// Largest magnitude of an integer a JSON number carries exactly (2^53); it also keeps every
// sum or difference of two such times or ids far from int64 overflow.
constexpr double kMaxExactInteger = 9007199254740992.0;

// Like ReadNumber for an integer field (JSON integers or integral floats) of at most 2^53.
bool ReadInteger(const json& object, const char* key, std::int64_t* out) {
  double value = 0;
  if (!ReadNumber(object, key, &value) || value != std::floor(value) ||
      std::abs(value) > kMaxExactInteger) {
    return false;
  }
  *out = static_cast<std::int64_t>(value);
  return true;
}

// Writes a field holding three finite numbers to `out`; false otherwise.
bool ReadVector(const json& object, const char* key, Eigen::Vector3d* out) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array() || it->size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const json& element = (*it)[i];
    if (!element.is_number()) return false;
    (*out)[i] = element.get<double>();
    if (!std::isfinite((*out)[i])) return false;
  }
  return true;
}

// An optional number: absent keeps `*out`; present must be finite.
bool ReadOptionalNumber(const json& object, const char* key, double* out) {
  return !object.contains(key) || ReadNumber(object, key, out);
}

// The chirality of a hand object, nullopt when its "type" is neither "left" nor "right".
std::optional<hand::HandSide> SideOf(const json& hand) {
  const auto it = hand.find("type");
  if (it == hand.end() || !it->is_string()) return std::nullopt;
  const auto& name = it->get_ref<const std::string&>();
  if (name == "right") return hand::HandSide::kRight;
  if (name == "left") return hand::HandSide::kLeft;
  return std::nullopt;
}

// The first integer of an array field, or -1.
std::int32_t FirstId(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array() || it->empty() || !(*it)[0].is_number_integer()) {
    return -1;
  }
  return (*it)[0].get<std::int32_t>();
}

}  // namespace

LeapJsonDecoder::Result LeapJsonDecoder::Decode(std::string_view line, hand::HandFrame* frame,
                                                LeapServiceGestures* gestures) {
  const json parsed = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded() || !parsed.is_object()) {
    error_ = "not a JSON object (malformed or truncated line)";
    return Result::kMalformed;
  }
  return DecodeParsed(parsed, frame, gestures);
}

LeapJsonDecoder::Result LeapJsonDecoder::DecodeParsed(const nlohmann::json& parsed,
                                                      hand::HandFrame* frame,
                                                      LeapServiceGestures* gestures) {
  if (parsed.contains("version") && !parsed.contains("timestamp")) return DecodeHeader(parsed);
  hand::HandFrame decoded;
  if (!DecodeFrame(parsed, &decoded) || !DecodeGestures(parsed, gestures)) {
    return Result::kMalformed;
  }
  gestures->frame_id = decoded.frame_id;
  gestures->timestamp_us = decoded.timestamp_us;
  decoded.receive_time_us = frame->receive_time_us;
  *frame = decoded;
  return Result::kFrame;
}

void LeapJsonDecoder::Reset() {
  memory_ = {};
  next_memory_slot_ = 0;
}

LeapJsonDecoder::Result LeapJsonDecoder::DecodeHeader(const json& header) {
  std::int64_t version = 0;
  if (!ReadInteger(header, "version", &version) || version != kProtocolVersion) {
    error_ = "header declares protocol version " + header["version"].dump() +
             "; this reader understands version 6 (Leap v2 WebSocket JSON)";
    return Result::kUnsupported;
  }
  const json* generator = nullptr;
  if (const auto meta = header.find("metadata"); meta != header.end() && meta->is_object()) {
    if (const auto it = meta->find("generatedBy"); it != meta->end()) generator = &*it;
  }
  repair_visible_time_ = !(generator && generator->is_string() &&
                           generator->get_ref<const std::string&>() == kRecorderName);
  return Result::kHeader;
}

bool LeapJsonDecoder::DecodeFrame(const json& json, hand::HandFrame* frame) {
  if (!ReadInteger(json, "id", &frame->frame_id) ||
      !ReadInteger(json, "timestamp", &frame->timestamp_us)) {
    error_ = "frame without an integer \"id\" and \"timestamp\"";
    return false;
  }
  const auto hands = json.find("hands");
  const auto pointables = json.find("pointables");
  if (hands == json.end() || !hands->is_array() || pointables == json.end() ||
      !pointables->is_array()) {
    error_ =
        "frame " + std::to_string(frame->frame_id) + " without \"hands\" and \"pointables\" arrays";
    return false;
  }
  const auto chosen = SelectHand(preference_, hands->size(), [&](std::size_t i) {
    return SideOf((*hands)[i]).value_or(hand::HandSide::kRight);
  });
  if (!chosen) return true;  // an explicit no-hand frame
  frame->hand.emplace();
  return DecodeHand((*hands)[*chosen], frame->timestamp_us, &*frame->hand) &&
         DecodeFingers(*pointables, &*frame->hand);
}

bool LeapJsonDecoder::DecodeHand(const json& json, std::int64_t timestamp_us,
                                 hand::HandState* out) {
  std::int64_t id = 0;
  const auto side = SideOf(json);
  if (!json.is_object() || !ReadInteger(json, "id", &id) || !side) {
    error_ = "hand without an integer \"id\" and a \"type\" of \"left\" or \"right\"";
    return false;
  }
  out->id = static_cast<std::int32_t>(id);
  out->side = *side;
  for (const auto& [key, vector] :
       {std::pair{"palmPosition", &out->palm_position_mm},
        std::pair{"palmVelocity", &out->palm_velocity_mm_s},
        std::pair{"palmNormal", &out->palm_normal}, std::pair{"direction", &out->direction}}) {
    if (!ReadVector(json, key, vector)) {
      error_ =
          "hand " + std::to_string(id) + ": \"" + key + "\" is missing or not 3 finite numbers";
      return false;
    }
  }
  double visible_s = 0;
  if (!ReadOptionalNumber(json, "grabStrength", &out->grab_strength) ||
      !ReadOptionalNumber(json, "pinchStrength", &out->pinch_strength) ||
      !ReadOptionalNumber(json, "confidence", &out->confidence) ||
      !ReadOptionalNumber(json, "timeVisible", &visible_s)) {
    error_ = "hand " + std::to_string(id) +
             ": grabStrength, pinchStrength, confidence or timeVisible is not a finite number";
    return false;
  }
  out->visible_time_us = VisibleTimeUs(out->id, visible_s, timestamp_us);
  return true;
}

bool LeapJsonDecoder::DecodeFingers(const json& pointables, hand::HandState* out) {
  for (const json& pointable : pointables) {
    std::int64_t hand_id = 0;
    std::int64_t type = 0;
    if (!pointable.is_object() || !ReadInteger(pointable, "handId", &hand_id)) {
      error_ = "pointable without an integer \"handId\"";
      return false;
    }
    if (hand_id != out->id) continue;
    if (!ReadInteger(pointable, "type", &type) || type < 0 ||
        type >= static_cast<std::int64_t>(hand::kFingerCount)) {
      error_ = "pointable of hand " + std::to_string(hand_id) +
               ": \"type\" is not 0 (thumb) … 4 (pinky)";
      return false;
    }
    hand::FingerState& finger = out->fingers[static_cast<std::size_t>(type)];
    if (!ReadVector(pointable, "tipPosition", &finger.tip_position_mm) ||
        (pointable.contains("tipVelocity") &&
         !ReadVector(pointable, "tipVelocity", &finger.tip_velocity_mm_s))) {
      error_ = "finger " + std::to_string(type) + " of hand " + std::to_string(hand_id) +
               ": tipPosition or tipVelocity is missing or not 3 finite numbers";
      return false;
    }
    const auto extended = pointable.find("extended");
    finger.extended =
        extended != pointable.end() && extended->is_boolean() && extended->get<bool>();
  }
  return true;
}

bool LeapJsonDecoder::DecodeGestures(const json& json, LeapServiceGestures* out) {
  out->Clear();
  const auto gestures = json.find("gestures");
  if (gestures == json.end()) return true;
  if (!gestures->is_array()) {
    error_ = "\"gestures\" is not an array";
    return false;
  }
  for (const auto& item : *gestures) {
    std::int64_t id = 0;
    if (!item.is_object() || !ReadInteger(item, "id", &id) || !item.contains("type") ||
        !item["type"].is_string()) {
      error_ = "gesture without an integer \"id\" and a \"type\" name";
      return false;
    }
    LeapServiceGesture gesture;
    gesture.id = static_cast<std::int32_t>(id);
    gesture.type = GestureTypeFromString(item["type"].get_ref<const std::string&>());
    if (item.contains("state") && item["state"].is_string()) {
      gesture.state = GestureStateFromString(item["state"].get_ref<const std::string&>());
    }
    gesture.hand_id = FirstId(item, "handIds");
    gesture.pointable_id = FirstId(item, "pointableIds");
    if (!ReadVector(item, "position", &gesture.position_mm)) {
      ReadVector(item, "center", &gesture.position_mm);
    }
    ReadInteger(item, "duration", &gesture.duration_us);
    out->Add(gesture);
  }
  return true;
}

LeapJsonDecoder::VisibleTimeMemory& LeapJsonDecoder::MemoryFor(std::int32_t hand_id,
                                                               std::int64_t timestamp_us) {
  for (auto& memory : memory_) {
    if (memory.hand_id == hand_id) return memory;
  }
  VisibleTimeMemory& slot = memory_[next_memory_slot_];
  next_memory_slot_ = (next_memory_slot_ + 1) % memory_.size();
  slot = VisibleTimeMemory{hand_id, timestamp_us, -1, 0};
  return slot;
}

// The v2 service's timeVisible is in seconds, but in every other frame of these recordings it
// carries the service clock (frame timestamp in seconds, rounded to 6 digits) instead. Such a
// value is replaced by the last trustworthy one advanced by the frame time that has passed
// (or the time this hand id has been in the recording, when none is known yet).
std::int64_t LeapJsonDecoder::VisibleTimeUs(std::int32_t hand_id, double reported_s,
                                            std::int64_t timestamp_us) {
  // Bounded like every integer field, so the sums below cannot overflow for a corrupt value.
  constexpr double kMaxSeconds = kMaxExactInteger * 1e-6;
  const double bounded_s = std::clamp(reported_s, -kMaxSeconds, kMaxSeconds);
  const auto reported_us = static_cast<std::int64_t>(std::llround(bounded_s * 1e6));
  if (!repair_visible_time_) return reported_us;
  VisibleTimeMemory& memory = MemoryFor(hand_id, timestamp_us);
  const double timestamp_s = static_cast<double>(timestamp_us) * 1e-6;
  const bool is_clock = std::abs(reported_s - timestamp_s) <= std::max(0.01, 1e-5 * timestamp_s);
  if (!is_clock) {
    memory.last_good_us = reported_us;
    memory.last_good_at_us = timestamp_us;
    return reported_us;
  }
  ++visible_time_repairs_;
  if (memory.last_good_us >= 0)
    return memory.last_good_us + (timestamp_us - memory.last_good_at_us);
  return timestamp_us - memory.first_seen_us;
}

}  // namespace handpick::sources
