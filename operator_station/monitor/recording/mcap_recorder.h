// Writes TelemetryTap messages into an MCAP file: one protobuf schema per message type
// (FileDescriptorSet), one channel per "/<robot>/<topic>" created on its first message,
// per-channel sequence numbers. No DDS here, so tests feed it directly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "shared/mcap/mcap_writer.h"
#include "shared/telemetry/telemetry_tap.h"

namespace handpick::recording {

class McapRecorder {
 public:
  // Creates the file (start-up; throws mcap::McapError).
  McapRecorder(const std::filesystem::path& path, mcap::McapWriterOptions options);

  // Appends one message; a new channel or schema is registered first.
  mcap::WriteStatus Record(const telemetry::TapMessage& message);
  // Writes the open chunk, bounding what a killed recorder loses.
  mcap::WriteStatus Flush() { return writer_.FlushChunk(); }
  // Finishes the file (summary, indexes, footer).
  mcap::WriteStatus Close() { return writer_.Close(); }

  const mcap::McapWriterStats& stats() const { return writer_.stats(); }
  std::size_t channel_count() const { return channel_ids_.size(); }
  int errno_value() const { return writer_.errno_value(); }

 private:
  std::uint16_t ChannelIdFor(const telemetry::TapMessage& message);
  std::uint16_t SchemaIdFor(const telemetry::ChannelSpec& spec);

  mcap::McapWriter writer_;
  std::map<std::string, std::uint16_t, std::less<>> channel_ids_;
  std::vector<std::uint16_t> schema_ids_;  // by AllChannelSpecs() index; 0 = not yet written
  std::vector<std::uint32_t> sequences_;   // next sequence number by channel id
};

}  // namespace handpick::recording
