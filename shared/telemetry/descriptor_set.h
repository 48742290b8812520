// Self-contained protobuf schemas for recordings and live views: MCAP and the Foxglove
// websocket protocol carry a message's schema as a serialized FileDescriptorSet.
#pragma once

#include <google/protobuf/descriptor.h>

#include <string>

namespace handpick::telemetry {

// The serialized google.protobuf.FileDescriptorSet holding `message`'s file and every file it
// imports (transitively), dependencies first, each file once.
std::string FileDescriptorSetBytes(const google::protobuf::Descriptor* message);

}  // namespace handpick::telemetry
