#include "shared/telemetry/telemetry_channels.h"

#include <vector>

#include "foxglove/CompressedVideo.pb.h"
#include "foxglove/FrameTransforms.pb.h"
#include "foxglove/Log.pb.h"
#include "shared/dds/topic_traits.h"
#include "shared/telemetry/converting_reader.h"

namespace handpick::telemetry {
namespace {

using wire::TopicId;

// The catalog entry of wire type T on `kTopic`, schema its protobuf mirror.
template <class T, TopicId kTopic>
ChannelSpec TopicSpec() {
  using P = wire::ProtoMirrorOf<T>;
  return ChannelSpec{
      .suffix = wire::ShortTopicName(kTopic),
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
#define HANDPICK_TOPIC_CHANNEL(id, c_type, dds_name, role, mirror) TopicSpec<c_type, TopicId::id>(),
      HANDPICK_WIRE_TOPICS(HANDPICK_TOPIC_CHANNEL)
#undef HANDPICK_TOPIC_CHANNEL
  };
  specs.push_back(ChannelSpec{"tf", foxglove::FrameTransforms::descriptor()->full_name(),
                              foxglove::FrameTransforms::descriptor(), std::nullopt,
                              dds::Role::kTelemetry, nullptr});
  specs.push_back(ChannelSpec{"log", foxglove::Log::descriptor()->full_name(),
                              foxglove::Log::descriptor(), std::nullopt, dds::Role::kEvent,
                              nullptr});
  specs.push_back(ChannelSpec{"video", foxglove::CompressedVideo::descriptor()->full_name(),
                              foxglove::CompressedVideo::descriptor(), std::nullopt,
                              dds::Role::kTelemetry, nullptr});
  return specs;
}

const std::vector<ChannelSpec>& Specs() {
  static const std::vector<ChannelSpec> specs = BuildSpecs();
  return specs;
}

}  // namespace

std::span<const ChannelSpec> AllChannelSpecs() { return Specs(); }

const ChannelSpec& SpecOf(wire::TopicId topic) { return Specs()[static_cast<std::size_t>(topic)]; }

const ChannelSpec& TransformsSpec() { return Specs()[wire::kAllTopics.size()]; }

const ChannelSpec& LogSpec() { return Specs()[wire::kAllTopics.size() + 1]; }

const ChannelSpec& VideoSpec() { return Specs()[wire::kAllTopics.size() + 2]; }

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
