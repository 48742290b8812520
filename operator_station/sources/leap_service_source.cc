#include "operator_station/sources/leap_service_source.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace handpick::sources {
namespace {

// What the station asks of the service after each handshake: frames even while another
// window has the focus, and the service's own gestures only when they are wanted.
std::vector<std::string> GreetingFor(const LeapServiceSourceOptions& options) {
  return {nlohmann::json{{"enableGestures", options.enable_service_gestures}}.dump(),
          nlohmann::json{{"background", true}}.dump(), nlohmann::json{{"focused", true}}.dump()};
}

}  // namespace

LeapServiceSource::LeapServiceSource(LeapServiceSourceOptions options)
    : options_(std::move(options)),
      url_text_(options_.url.ToString()),
      log_(logging::Get("sources.leap_service")),
      reader_(options_.hand_preference) {
  LeapServiceLinkOptions link;
  link.url = options_.url;
  link.greeting = GreetingFor(options_);
  link.first_retry_delay = options_.first_retry_delay;
  link.max_retry_delay = options_.max_retry_delay;
  link.quiet_after = options_.hand_gap;
  link_ = std::make_unique<LeapServiceLink>(
      std::move(link), LeapServiceLinkHandlers{[this] { OnConnected(); },
                                               [this](std::string_view text) { OnMessage(text); },
                                               [this](const std::string& why) { OnLost(why); },
                                               [this] { OnQuiet(); }});
}

LeapServiceSource::~LeapServiceSource() { link_.reset(); }

SourceStatus LeapServiceSource::Next(hand::HandFrame* out, std::chrono::microseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!frame_ready_.wait_for(lock, timeout, [this] { return loss_to_report_ || count_ > 0; })) {
    return SourceStatus::kNoFrame;
  }
  if (loss_to_report_) {
    loss_to_report_ = false;
    return SourceStatus::kDeviceLost;
  }
  *out = queue_[head_];
  head_ = (head_ + 1) % kQueueCapacity;
  --count_;
  ++health_.frames_delivered;
  return SourceStatus::kFrame;
}

SourceHealth LeapServiceSource::Health() const {
  std::lock_guard lock(mutex_);
  return health_;
}

SourceState LeapServiceSource::State() const {
  std::lock_guard lock(mutex_);
  return health_.state;
}

std::string LeapServiceSource::service_version() const {
  std::lock_guard lock(mutex_);
  return service_version_;
}

std::string LeapServiceSource::Describe() const {
  std::lock_guard lock(mutex_);
  const std::string service = service_version_.empty() ? "" : ", service " + service_version_;
  return "Leap service " + url_text_ + " (WebSocket JSON protocol 6" + service + "), " +
         std::string(ToString(health_.state));
}

void LeapServiceSource::OnConnected() {
  reader_.Reset();
  new_connection_ = true;
  log_->info("connected to the Leap service at {}", url_text_);
  std::lock_guard lock(mutex_);
  EnterState(SourceState::kWaitingForDevice, true);
}

void LeapServiceSource::OnMessage(std::string_view text) {
  switch (reader_.Read(text, &scratch_, &gestures_)) {
    case LeapServiceReader::Kind::kFrame:
      return AcceptFrame();
    case LeapServiceReader::Kind::kVersion: {
      log_->info(
          "the Leap service at {} announced protocol version 6 (service {})", url_text_,
          reader_.service_version().empty() ? "of unknown version" : reader_.service_version());
      std::lock_guard lock(mutex_);
      service_version_ = reader_.service_version();
      return;
    }
    case LeapServiceReader::Kind::kDevice:
      return OnDevice(reader_.device());
    case LeapServiceReader::Kind::kMalformed:
    case LeapServiceReader::Kind::kUnsupported:
      return Skip(reader_.error());
    case LeapServiceReader::Kind::kIgnored:
      return;
  }
}

void LeapServiceSource::OnDevice(const LeapDeviceReport& device) {
  if (device.attached && device.streaming) {
    log_->info("the Leap device is streaming");
    std::lock_guard lock(mutex_);
    EnterState(SourceState::kStreaming, true);
    return;
  }
  EndHand("the device stopped");
  std::lock_guard lock(mutex_);
  if (device.attached) {
    log_->warn("the Leap device is attached but not streaming");
    EnterState(SourceState::kWaitingForDevice, true);
  } else {
    ReportLoss(SourceState::kDeviceLost,
               "the Leap service reports its device detached: plug the Leap controller in again");
  }
}

void LeapServiceSource::OnLost(const std::string& why) {
  new_connection_ = true;
  EndHand("the service connection ended");
  std::lock_guard lock(mutex_);
  if (health_.state == SourceState::kServiceLost) {
    health_.last_error = why;  // still away: one report per loss, the latest reason kept
    return;
  }
  ReportLoss(SourceState::kServiceLost,
             why + " (is the Leap tracking service running? reconnecting with back-off)");
}

void LeapServiceSource::OnQuiet() { EndHand("no frame for the hand-gap time"); }

void LeapServiceSource::AcceptFrame() {
  const std::int64_t now_us = SteadyNowUs();
  scratch_.receive_time_us = now_us;
  if (new_connection_ && has_last_ &&
      scratch_.timestamp_us + timestamp_offset_us_ <= last_timestamp_us_) {
    // A restarted service starts its clock again: continue the timeline after the gap.
    timestamp_offset_us_ = last_timestamp_us_ +
                           std::max<std::int64_t>(now_us - last_receive_us_, 1) -
                           scratch_.timestamp_us;
  }
  new_connection_ = false;
  scratch_.timestamp_us += timestamp_offset_us_;
  if (has_last_ && scratch_.timestamp_us <= last_timestamp_us_) {
    return Skip("frame " + std::to_string(scratch_.frame_id) +
                ": timestamp not after the previous frame's; dropped");
  }
  Remember(scratch_);
  std::lock_guard lock(mutex_);
  if (health_.state != SourceState::kStreaming) {
    log_->info("Leap frames are flowing");
    EnterState(SourceState::kStreaming, true);
  }
  Push(scratch_);
}

void LeapServiceSource::EndHand(const char* why) {
  if (!has_last_ || !last_had_hand_) return;
  const std::int64_t now_us = SteadyNowUs();
  hand::HandFrame no_hand;
  no_hand.frame_id = last_frame_id_;
  // Just after the last frame: the service's next frames, however soon, stay after it.
  no_hand.timestamp_us = last_timestamp_us_ + 1;
  no_hand.receive_time_us = now_us;
  Remember(no_hand);
  log_->info("hand lost: {}", why);
  std::lock_guard lock(mutex_);
  Push(no_hand);
}

void LeapServiceSource::Remember(const hand::HandFrame& frame) {
  has_last_ = true;
  last_had_hand_ = frame.hand.has_value();
  last_frame_id_ = frame.frame_id;
  last_timestamp_us_ = frame.timestamp_us;
  last_receive_us_ = frame.receive_time_us;
}

void LeapServiceSource::Skip(const std::string& why) {
  std::lock_guard lock(mutex_);
  ++health_.frames_skipped;
  ++health_.errors;
  health_.last_error = "Leap service " + url_text_ + ": " + why;
  if (skip_log_throttle_.Allow(std::chrono::steady_clock::now())) {
    log_->warn("skipped a message: {} ({} skipped in all)", health_.last_error,
               health_.frames_skipped);
  }
}

void LeapServiceSource::Push(const hand::HandFrame& frame) {
  if (count_ == kQueueCapacity) {  // the reader fell behind: the oldest frame matters least
    head_ = (head_ + 1) % kQueueCapacity;
    --count_;
    ++health_.frames_skipped;
  }
  queue_[(head_ + count_) % kQueueCapacity] = frame;
  ++count_;
  frame_ready_.notify_one();
}

void LeapServiceSource::ReportLoss(SourceState state, const std::string& what) {
  EnterState(state, false);
  ++health_.errors;
  health_.last_error = what;
  loss_to_report_ = true;
  frame_ready_.notify_one();
  log_->warn("{}", what);
}

void LeapServiceSource::EnterState(SourceState state, bool connected) {
  health_.state = state;
  health_.connected = connected;
}

}  // namespace handpick::sources
