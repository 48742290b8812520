#include "operator_station/sources/mcap_source.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace handpick::sources {
namespace {

constexpr std::string_view kHandFrameSuffix = "/hand_frame";
constexpr std::int64_t kMinLoopGapUs = 1;

bool IsHandFrameChannel(const mcap::McapChannel* channel) {
  return channel != nullptr && channel->topic.size() > kHandFrameSuffix.size() &&
         channel->topic.ends_with(kHandFrameSuffix);
}

Eigen::Vector3d VectorOf(const telemetry::Vec3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::runtime_error("cannot open MCAP recording " + path.string() +
                             ": check the path and permissions");
  }
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

}  // namespace

McapSource::McapSource(McapSourceOptions options)
    : options_(std::move(options)),
      file_bytes_(ReadWholeFile(options_.path)),
      pacer_(options_.realtime) {
  reader_.emplace(file_bytes_);
  if (!LoadPending()) {
    throw std::runtime_error(
        "MCAP recording " + options_.path.string() +
        " holds no hand frames (/<robot>/hand_frame): record with 'handpick-monitor record' "
        "while an operator station runs (reader stopped: " +
        std::string(mcap::ReadEndName(reader_->end())) + " " + reader_->detail() + ")");
  }
  health_.connected = true;
}

std::string McapSource::Describe() const {
  return "mcap " + options_.path.string() + " " + channel_ +
         (options_.realtime ? " (realtime" : " (as fast as possible") +
         (options_.loop ? ", loop)" : ")");
}

SourceStatus McapSource::Next(hand::HandFrame* out, std::chrono::microseconds timeout) {
  if (!has_pending_ && !LoadPending() && !(options_.loop && RestartLoop())) {
    health_.state = SourceState::kEnded;
    return SourceStatus::kEnd;
  }
  if (!pacer_.WaitUntilDue(pending_time_us_, timeout)) return SourceStatus::kNoFrame;
  ToHandFrame(pending_, out);
  has_pending_ = false;
  ++health_.frames_delivered;
  health_.state = SourceState::kStreaming;
  return SourceStatus::kFrame;
}

bool McapSource::LoadPending() {
  while (auto message = reader_->Next()) {
    if (!IsHandFrameChannel(message->channel)) continue;
    if (channel_.empty()) channel_ = message->channel->topic;
    if (message->channel->topic != channel_) continue;
    const std::int64_t previous_time = last_time_us_;
    if (!pending_.ParseFromArray(message->data.data(), static_cast<int>(message->data.size())) ||
        (frames_this_pass_ > 0 && pending_.source_time_us() + time_offset_us_ < previous_time)) {
      ++health_.frames_skipped;
      ++health_.errors;
      health_.last_error = "skipped an undecodable or out-of-order hand frame in " + channel_;
      continue;
    }
    pending_time_us_ = pending_.source_time_us() + time_offset_us_;
    if (frames_this_pass_++ == 0) {
      first_time_us_ = pending_time_us_;
      first_id_ = pending_.frame_id();
    }
    last_time_us_ = pending_time_us_;
    last_id_ = pending_.frame_id();
    has_pending_ = true;
    return true;
  }
  return false;
}

// Starts the next pass with times and ids continuing after the last frame delivered.
bool McapSource::RestartLoop() {
  if (frames_this_pass_ < 2) return false;
  const std::int64_t span_us = last_time_us_ - first_time_us_;
  const std::int64_t period_us = span_us / static_cast<std::int64_t>(frames_this_pass_ - 1);
  time_offset_us_ += span_us + std::max(period_us, kMinLoopGapUs);
  id_offset_ += last_id_ - first_id_ + 1;
  frames_this_pass_ = 0;
  reader_.emplace(file_bytes_);
  return LoadPending();
}

void McapSource::ToHandFrame(const telemetry::HandFrameSample& sample, hand::HandFrame* out) {
  out->frame_id = sample.frame_id() + id_offset_;
  out->timestamp_us = pending_time_us_;
  out->receive_time_us = SteadyNowUs();
  if (!sample.hand_present()) {
    out->hand.reset();
    previous_hand_.reset();
    return;
  }
  if (!previous_hand_) {
    ++hand_id_;  // a new hand appears after an absence
    hand_since_us_ = pending_time_us_;
  }
  hand::HandState& hand = out->hand.emplace();
  hand.id = hand_id_;
  hand.side = options_.side;
  hand.palm_position_mm = VectorOf(sample.palm_position_mm());
  hand.palm_normal = VectorOf(sample.palm_normal());
  hand.grab_strength = sample.grab_strength();
  hand.pinch_strength = sample.pinch_strength();
  hand.visible_time_us = pending_time_us_ - hand_since_us_;
  for (int i = 0; i < sample.fingertips_mm_size() && i < static_cast<int>(hand::kFingerCount);
       ++i) {
    hand.fingers[static_cast<std::size_t>(i)].tip_position_mm = VectorOf(sample.fingertips_mm(i));
  }
  // The recording has no velocities: estimate the palm's from the previous frame.
  const double dt_s = static_cast<double>(pending_time_us_ - previous_time_us_) * 1e-6;
  if (previous_hand_ && dt_s > 0) {
    hand.palm_velocity_mm_s = (hand.palm_position_mm - previous_hand_->palm_position_mm) / dt_s;
  }
  previous_hand_ = hand;
  previous_time_us_ = pending_time_us_;
}

}  // namespace handpick::sources
