#include "shared/telemetry/telemetry_tap.h"

#include <chrono>

#include "shared/telemetry/foxglove_convert.h"
#include "shared/telemetry/link_transforms.h"

namespace handpick::telemetry {
namespace {

std::int64_t WallClockNanos() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::size_t IndexOf(const ChannelSpec& spec) {
  return static_cast<std::size_t>(&spec - AllChannelSpecs().data());
}

}  // namespace

TelemetryTap::TelemetryTap(const dds::Participant& participant, TapOptions options,
                           TapCallback callback)
    : options_(std::move(options)),
      callback_(std::move(callback)),
      waitset_(participant, wire::kAllTopics.size()),
      sink_([this](const TakenSample& sample) { OnSample(sample); }) {
  for (wire::TopicId topic : wire::kAllTopics) {
    const ChannelSpec& spec = SpecOf(topic);
    TopicReaderOptions reader_options{
        .robot_id = options_.robot_id,
        .qos = options_.reader_qos ? options_.reader_qos(spec.role) : dds::QosFor(spec.role),
        .max_samples_per_take = options_.max_samples_per_take};
    readers_.push_back(spec.make_reader(participant, reader_options));
    waitset_.AttachData(readers_.back()->handle(), static_cast<dds::WaitToken>(topic));
  }
}

dds::Status TelemetryTap::Poll(std::chrono::nanoseconds timeout) {
  const auto woke = waitset_.Wait(timeout);
  if (!woke.ok()) return woke.status();
  if (woke->empty()) return {};
  return Drain();
}

dds::Status TelemetryTap::Drain() {
  for (const auto& reader : readers_) {
    now_ns_ = WallClockNanos();
    if (dds::Status status = reader->Drain(sink_); !status.ok()) return status;
  }
  return {};
}

void TelemetryTap::OnSample(const TakenSample& sample) {
  const ChannelSpec& spec = SpecOf(sample.topic);
  // A camera frame goes out once, as video: the same bytes twice would double the recording.
  if (sample.topic != wire::TopicId::kCameraFrame) {
    Emit(spec, sample.robot_id, now_ns_, sample.source_time_ns, sample.message);
  }
  EmitDerived(sample, now_ns_);
}

// The link transforms of a joint state, the log line of a fault and the video frame of a
// camera frame, on their own channels.
void TelemetryTap::EmitDerived(const TakenSample& sample, std::int64_t log_time_ns) {
  if (sample.topic == wire::TopicId::kJointState && options_.arm) {
    const auto& state = *static_cast<const handpick_JointState*>(sample.wire_sample);
    FillLinkTransforms(*options_.arm, JointAnglesOf(state), state.time_us * 1000,
                       ChannelsOf(sample.robot_id).frame_prefix, &transforms_);
    Emit(TransformsSpec(), sample.robot_id, log_time_ns, sample.source_time_ns, transforms_);
  } else if (sample.topic == wire::TopicId::kFault && options_.fault_logs) {
    FaultLogInto(*static_cast<const handpick_Fault*>(sample.wire_sample), &log_);
    Emit(LogSpec(), sample.robot_id, log_time_ns, sample.source_time_ns, log_);
  } else if (sample.topic == wire::TopicId::kCameraFrame) {
    CompressedVideoInto(*static_cast<const handpick_CameraFrame*>(sample.wire_sample),
                        ChannelsOf(sample.robot_id).frame_prefix, &video_);
    Emit(VideoSpec(), sample.robot_id, log_time_ns, sample.source_time_ns, video_);
  }
}

void TelemetryTap::Emit(const ChannelSpec& spec, std::string_view robot_id,
                        std::int64_t log_time_ns, std::int64_t publish_time_ns,
                        const google::protobuf::Message& message) {
  buffer_.clear();
  message.AppendToString(&buffer_);
  ++delivered_;
  const std::string& channel = ChannelsOf(robot_id).names[IndexOf(spec)];
  callback_(TapMessage{spec, channel, robot_id, log_time_ns, publish_time_ns, buffer_, message});
}

TelemetryTap::RobotChannels& TelemetryTap::ChannelsOf(std::string_view robot_id) {
  for (RobotChannels& robot : robots_) {
    if (robot.robot_id == robot_id) return robot;
  }
  // First sample of this robot: build its channel names and frame prefix once.
  RobotChannels& added = robots_.emplace_back();
  added.robot_id = robot_id;
  added.frame_prefix = std::string(robot_id) + "/";
  for (const ChannelSpec& each : AllChannelSpecs()) {
    added.names.push_back(ChannelName(robot_id, each));
  }
  return added;
}

}  // namespace handpick::telemetry
