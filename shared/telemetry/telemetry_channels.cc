#include "shared/telemetry/telemetry_channels.h"

#include <vector>

#include "foxglove/FrameTransforms.pb.h"
#include "foxglove/Log.pb.h"
#include "shared/dds/topic_traits.h"
#include "shared/telemetry/converting_reader.h"

namespace handpick::telemetry {
namespace {

using monitor::TopicId;

// The catalog entry of wire type T mirrored by protobuf type P on `topic`.
template <class T, class P, TopicId kTopic>
ChannelSpec TopicSpec() {
  return ChannelSpec{
      .suffix = monitor::ShortTopicName(kTopic),
      .schema_name = P::descriptor()->full_name(),
      .descriptor = P::descriptor(),
      .topic = kTopic,
      .role = dds::TopicTraits<T>::kRole,
      .make_reader = [](const dds::Participant& participant,
                        const TopicReaderOptions& options) -> std::unique_ptr<TopicReader> {
        return MakeConvertingReader<T, P>(kTopic, participant, options);
      }};
}

std::vector<ChannelSpec> BuildSpecs() {
  std::vector<ChannelSpec> specs = {
      TopicSpec<handpick_TargetPose, TargetPose, TopicId::kTargetPose>(),
      TopicSpec<handpick_GestureEvent, GestureEvent, TopicId::kGestureEvent>(),
      TopicSpec<handpick_OperatorCommand, OperatorCommand, TopicId::kOperatorCommand>(),
      TopicSpec<handpick_HandFrameSample, HandFrameSample, TopicId::kHandFrame>(),
      TopicSpec<handpick_JointState, JointState, TopicId::kJointState>(),
      TopicSpec<handpick_RobotStatus, RobotStatus, TopicId::kRobotStatus>(),
      TopicSpec<handpick_HarvestEvent, HarvestEvent, TopicId::kHarvestEvent>(),
      TopicSpec<handpick_Fault, Fault, TopicId::kFault>(),
  };
  specs.push_back(ChannelSpec{"tf", foxglove::FrameTransforms::descriptor()->full_name(),
                              foxglove::FrameTransforms::descriptor(), std::nullopt,
                              dds::Role::kTelemetry, nullptr});
  specs.push_back(ChannelSpec{"log", foxglove::Log::descriptor()->full_name(),
                              foxglove::Log::descriptor(), std::nullopt, dds::Role::kEvent,
                              nullptr});
  return specs;
}

const std::vector<ChannelSpec>& Specs() {
  static const std::vector<ChannelSpec> specs = BuildSpecs();
  return specs;
}

}  // namespace

std::span<const ChannelSpec> AllChannelSpecs() { return Specs(); }

const ChannelSpec& SpecOf(monitor::TopicId topic) {
  return Specs()[static_cast<std::size_t>(topic)];
}

const ChannelSpec& TransformsSpec() { return Specs()[monitor::kAllTopics.size()]; }

const ChannelSpec& LogSpec() { return Specs()[monitor::kAllTopics.size() + 1]; }

std::string ChannelName(std::string_view robot_id, const ChannelSpec& spec) {
  std::string name;
  name.reserve(robot_id.size() + spec.suffix.size() + 2);
  name.append("/").append(robot_id).append("/").append(spec.suffix);
  return name;
}

std::optional<ParsedChannel> ParseChannelName(std::string_view channel) {
  if (channel.size() < 3 || channel.front() != '/') return std::nullopt;
  const std::size_t slash = channel.rfind('/');
  if (slash == 0) return std::nullopt;
  const std::string_view robot = channel.substr(1, slash - 1);
  const std::string_view suffix = channel.substr(slash + 1);
  for (const ChannelSpec& spec : Specs()) {
    if (spec.suffix == suffix && !robot.empty()) return ParsedChannel{std::string(robot), &spec};
  }
  return std::nullopt;
}

}  // namespace handpick::telemetry
