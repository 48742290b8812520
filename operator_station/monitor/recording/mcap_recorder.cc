#include "operator_station/monitor/recording/mcap_recorder.h"

#include <utility>

#include "shared/telemetry/descriptor_set.h"

namespace handpick::recording {

McapRecorder::McapRecorder(const std::filesystem::path& path, mcap::McapWriterOptions options)
    : writer_(path, std::move(options)), schema_ids_(telemetry::AllChannelSpecs().size(), 0) {}

mcap::WriteStatus McapRecorder::Record(const telemetry::TapMessage& message) {
  const std::uint16_t channel = ChannelIdFor(message);
  const std::uint32_t sequence = sequences_[channel]++;
  return writer_.WriteMessage(channel, sequence, static_cast<std::uint64_t>(message.log_time_ns),
                              static_cast<std::uint64_t>(message.publish_time_ns), message.data);
}

std::uint16_t McapRecorder::ChannelIdFor(const telemetry::TapMessage& message) {
  if (const auto found = channel_ids_.find(message.channel); found != channel_ids_.end()) {
    return found->second;
  }
  const std::uint16_t schema = SchemaIdFor(message.spec);
  const std::uint16_t id = writer_.AddChannel(schema, message.channel, "protobuf",
                                              {{"robot_id", std::string(message.robot_id)}});
  channel_ids_.emplace(std::string(message.channel), id);
  sequences_.push_back(0);
  return id;
}

std::uint16_t McapRecorder::SchemaIdFor(const telemetry::ChannelSpec& spec) {
  const auto index = static_cast<std::size_t>(&spec - telemetry::AllChannelSpecs().data());
  std::uint16_t& id = schema_ids_[index];
  if (id == 0) {
    id = writer_.AddSchema(spec.schema_name, "protobuf",
                           telemetry::FileDescriptorSetBytes(spec.descriptor));
  }
  return id;
}

}  // namespace handpick::recording
