#include "operator_station/sources/leap_json_encoder.h"

#include <nlohmann/json.hpp>

#include "operator_station/sources/leap_json_decoder.h"

namespace handpick::sources {
namespace {

using nlohmann::json;

json Vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json EncodeHand(const hand::HandState& hand) {
  return json{{"id", hand.id},
              {"type", hand.side == hand::HandSide::kLeft ? "left" : "right"},
              {"palmPosition", Vector(hand.palm_position_mm)},
              {"palmVelocity", Vector(hand.palm_velocity_mm_s)},
              {"palmNormal", Vector(hand.palm_normal)},
              {"direction", Vector(hand.direction)},
              {"grabStrength", hand.grab_strength},
              {"pinchStrength", hand.pinch_strength},
              {"confidence", hand.confidence},
              {"timeVisible", static_cast<double>(hand.visible_time_us) * 1e-6}};
}

json EncodeFingers(const hand::HandState& hand) {
  json pointables = json::array();
  for (std::size_t type = 0; type < hand::kFingerCount; ++type) {
    const hand::FingerState& finger = hand.fingers[type];
    pointables.push_back({{"id", hand.id * 10 + static_cast<int>(type)},
                          {"handId", hand.id},
                          {"type", type},
                          {"tipPosition", Vector(finger.tip_position_mm)},
                          {"tipVelocity", Vector(finger.tip_velocity_mm_s)},
                          {"extended", finger.extended}});
  }
  return pointables;
}

json EncodeGestures(const LeapServiceGestures* gestures) {
  json out = json::array();
  for (std::size_t i = 0; gestures != nullptr && i < gestures->count; ++i) {
    const LeapServiceGesture& g = gestures->items[i];
    json item{{"id", g.id},
              {"type", ToString(g.type)},
              {"state", ToString(g.state)},
              {"position", Vector(g.position_mm)},
              {"duration", g.duration_us}};
    if (g.hand_id >= 0) item["handIds"] = json::array({g.hand_id});
    if (g.pointable_id >= 0) item["pointableIds"] = json::array({g.pointable_id});
    out.push_back(std::move(item));
  }
  return out;
}

}  // namespace

std::string EncodeLeapJsonHeader(std::string_view name) {
  return json{{"version", LeapJsonDecoder::kProtocolVersion},
              {"recording", name},
              {"metadata",
               {{"generatedBy", LeapJsonDecoder::kRecorderName},
                {"protocolVersion", LeapJsonDecoder::kProtocolVersion}}}}
      .dump();
}

std::string EncodeLeapJsonFrame(const hand::HandFrame& frame, const LeapServiceGestures* gestures) {
  json hands = json::array();
  json pointables = json::array();
  if (frame.hand) {
    hands.push_back(EncodeHand(*frame.hand));
    pointables = EncodeFingers(*frame.hand);
  }
  return json{{"id", frame.frame_id},
              {"timestamp", frame.timestamp_us},
              {"hands", std::move(hands)},
              {"pointables", std::move(pointables)},
              {"gestures", EncodeGestures(gestures)}}
      .dump();
}

}  // namespace handpick::sources
