#include "operator_station/sources/leapc_source.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "operator_station/sources/leapc_library.h"
#include "shared/logging/logging.h"

namespace handpick::sources {
namespace {

Eigen::Vector3d ToVector(const LEAP_VECTOR& v) { return Eigen::Vector3d(v.v[0], v.v[1], v.v[2]); }

std::string ResultText(eLeapRS result) {
  char hex[16];
  std::snprintf(hex, sizeof(hex), "0x%08X", static_cast<unsigned>(result));
  return std::string("LeapC result ") + hex;
}

hand::HandSide SideOf(const LEAP_HAND& hand) {
  return hand.type == eLeapHandType_Left ? hand::HandSide::kLeft : hand::HandSide::kRight;
}

}  // namespace

// Owns the LeapC connection and the fingertip history used to estimate tip velocities.
struct LeapCSource::Connection {
  std::shared_ptr<const LeapCLibrary> library;
  LEAP_CONNECTION handle = nullptr;
  HandPreference preference = HandPreference::kPreferRight;
  std::uint32_t previous_hand_id = 0;
  bool has_previous = false;
  std::int64_t previous_timestamp_us = 0;
  std::array<Eigen::Vector3d, hand::kFingerCount> previous_tips{};

  // Fills `out` from `event`; false when the chosen hand holds non-finite values.
  bool Convert(const LEAP_TRACKING_EVENT& event, hand::HandFrame* out);
  void ConvertHand(const LEAP_HAND& in, std::int64_t timestamp_us, hand::HandState* out);
  // Applies one polled message to `health`; a status when Next() should return it now.
  std::optional<SourceStatus> Handle(const LEAP_CONNECTION_MESSAGE& message, hand::HandFrame* out,
                                     SourceHealth* health);
  // Records a tracking frame; nullopt (frame skipped) when it holds non-finite values.
  std::optional<SourceStatus> HandleTracking(const LEAP_TRACKING_EVENT& event, hand::HandFrame* out,
                                             SourceHealth* health);
  // Records a loss: device or service, reported to the caller once.
  static SourceStatus Lost(SourceState state, const std::string& what, SourceHealth* health);
  // Records an unrecoverable error.
  static SourceStatus Failed(const std::string& what, SourceHealth* health);
};

std::optional<SourceStatus> LeapCSource::Connection::Handle(const LEAP_CONNECTION_MESSAGE& message,
                                                            hand::HandFrame* out,
                                                            SourceHealth* health) {
  switch (message.type) {
    case eLeapEventType_Tracking:
      return HandleTracking(*message.tracking_event, out, health);
    case eLeapEventType_Connection:
      if (health->state != SourceState::kStreaming) health->state = SourceState::kWaitingForDevice;
      return std::nullopt;
    case eLeapEventType_Device:
      health->connected = true;
      health->state = SourceState::kStreaming;
      return std::nullopt;
    case eLeapEventType_ConnectionLost:
      return Lost(SourceState::kServiceLost,
                  "the connection to the Ultraleap tracking service was lost: is it running?",
                  health);
    case eLeapEventType_DeviceLost:
      return Lost(SourceState::kDeviceLost, "the Leap device was unplugged or closed", health);
    case eLeapEventType_DeviceFailure:
      return Lost(SourceState::kDeviceLost,
                  "the Leap device failed (USB or hardware): reconnect it", health);
    default:
      return std::nullopt;
  }
}

std::optional<SourceStatus> LeapCSource::Connection::HandleTracking(
    const LEAP_TRACKING_EVENT& event, hand::HandFrame* out, SourceHealth* health) {
  hand::HandFrame frame;
  if (!Convert(event, &frame)) {
    ++health->frames_skipped;
    ++health->errors;
    health->last_error = "LeapC frame " + std::to_string(event.info.frame_id) +
                         ": non-finite palm values; frame dropped";
    return std::nullopt;
  }
  *out = frame;
  health->connected = true;
  health->state = SourceState::kStreaming;
  ++health->frames_delivered;
  return SourceStatus::kFrame;
}

SourceStatus LeapCSource::Connection::Lost(SourceState state, const std::string& what,
                                           SourceHealth* health) {
  health->connected = false;
  health->state = state;
  ++health->errors;
  health->last_error = what;
  logging::Get("sources.leapc")->warn("{}", what);
  return SourceStatus::kDeviceLost;
}

SourceStatus LeapCSource::Connection::Failed(const std::string& what, SourceHealth* health) {
  health->connected = false;
  health->state = SourceState::kFailed;
  ++health->errors;
  health->last_error = what;
  logging::Get("sources.leapc")->error("{}", what);
  return SourceStatus::kError;
}

bool LeapCSource::Connection::Convert(const LEAP_TRACKING_EVENT& event, hand::HandFrame* out) {
  out->frame_id = event.info.frame_id;
  out->timestamp_us = event.info.timestamp;
  out->receive_time_us = SteadyNowUs();
  const auto chosen =
      SelectHand(preference, event.nHands, [&](std::size_t i) { return SideOf(event.pHands[i]); });
  if (!chosen) {
    out->hand.reset();
    has_previous = false;
    return true;
  }
  hand::HandState state;
  ConvertHand(event.pHands[*chosen], event.info.timestamp, &state);
  if (!state.palm_position_mm.allFinite() || !state.direction.allFinite()) return false;
  out->hand = state;
  return true;
}

void LeapCSource::Connection::ConvertHand(const LEAP_HAND& in, std::int64_t timestamp_us,
                                          hand::HandState* out) {
  out->id = static_cast<std::int32_t>(in.id);
  out->side = SideOf(in);
  out->palm_position_mm = ToVector(in.palm.position);
  out->palm_velocity_mm_s = ToVector(in.palm.velocity);
  out->palm_normal = ToVector(in.palm.normal);
  out->direction = ToVector(in.palm.direction);
  out->grab_strength = in.grab_strength;
  out->pinch_strength = in.pinch_strength;
  out->confidence = in.confidence;
  out->visible_time_us = static_cast<std::int64_t>(in.visible_time);
  const bool same_hand =
      has_previous && previous_hand_id == in.id && timestamp_us > previous_timestamp_us;
  const double dt_s = static_cast<double>(timestamp_us - previous_timestamp_us) * 1e-6;
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    const LEAP_DIGIT& digit = in.digits[f];
    hand::FingerState& finger = out->fingers[f];
    finger.tip_position_mm = ToVector(digit.bones[3].next_joint);
    finger.extended = digit.is_extended != 0;
    finger.tip_velocity_mm_s =
        same_hand ? Eigen::Vector3d((finger.tip_position_mm - previous_tips[f]) / dt_s)
                  : Eigen::Vector3d::Zero();
    previous_tips[f] = finger.tip_position_mm;
  }
  previous_hand_id = in.id;
  previous_timestamp_us = timestamp_us;
  has_previous = true;
}

LeapCSource::LeapCSource(LeapCSourceOptions options) : connection_(std::make_unique<Connection>()) {
  connection_->library = LeapCLibrary::Open(options.library_path);
  connection_->preference = options.hand_preference;
  const LeapCFunctions& api = connection_->library->api();
  logging::Get("sources.leapc")->info("LeapC from {}", connection_->library->path());
  const eLeapRS created = api.create_connection(nullptr, &connection_->handle);
  if (created != eLeapRS_Success || connection_->handle == nullptr) {
    throw std::runtime_error("LeapCreateConnection failed (" + ResultText(created) +
                             "): is the Ultraleap tracking software installed?");
  }
  const eLeapRS opened = api.open_connection(connection_->handle);
  if (opened != eLeapRS_Success) {
    api.destroy_connection(connection_->handle);
    throw std::runtime_error("LeapOpenConnection failed (" + ResultText(opened) +
                             "): start the Ultraleap tracking service and retry");
  }
}

LeapCSource::~LeapCSource() {
  const LeapCFunctions& api = connection_->library->api();
  api.close_connection(connection_->handle);
  api.destroy_connection(connection_->handle);
}

std::string LeapCSource::Describe() const {
  return "LeapC device (Ultraleap tracking service, " + connection_->library->path() + "), " +
         std::string(ToString(health_.state));
}

SourceStatus LeapCSource::Next(hand::HandFrame* out, std::chrono::microseconds timeout) {
  if (health_.state == SourceState::kFailed) return SourceStatus::kError;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    LEAP_CONNECTION_MESSAGE message{};
    const eLeapRS result = connection_->library->api().poll_connection(
        connection_->handle, static_cast<std::uint32_t>(std::max<std::int64_t>(left.count(), 0)),
        &message);
    if (result == eLeapRS_Timeout) return SourceStatus::kNoFrame;
    if (result != eLeapRS_Success) {
      return Connection::Failed("LeapPollConnection failed (" + ResultText(result) +
                                    "): restart the station after checking the tracking service",
                                &health_);
    }
    const std::optional<SourceStatus> status = connection_->Handle(message, out, &health_);
    if (status) return *status;
    if (std::chrono::steady_clock::now() >= deadline) return SourceStatus::kNoFrame;
  }
}

}  // namespace handpick::sources
