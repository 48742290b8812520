// The telemetry channel catalog: for every handpick DDS topic (and the derived link
// transforms, fault log and camera video) its channel name "/<robot>/<suffix>", protobuf schema and
// a factory for a converting DDS reader. Recorders and the Foxglove bridge share it.
#pragma once

#include <google/protobuf/descriptor.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "shared/dds/participant.h"
#include "shared/dds/qos.h"
#include "shared/telemetry/topic_reader.h"
#include "shared/wire/topic_catalog.h"

namespace handpick::telemetry {

struct ChannelSpec {
  std::string_view suffix;                         // "joint_state", "tf", "log"
  std::string_view schema_name;                    // "handpick.telemetry.JointState"
  const google::protobuf::Descriptor* descriptor;  // the schema's message type
  std::optional<wire::TopicId> topic;              // the DDS topic; none for tf and log
  dds::Role role;                                  // QoS role of the topic (tf: telemetry)
  // Makes the converting reader of `topic` (nullptr for tf and log). Start-up only; throws
  // dds::DdsError.
  std::unique_ptr<TopicReader> (*make_reader)(const dds::Participant& participant,
                                              const TopicReaderOptions& options);
};

// Every channel kind: the topics in wire::kAllTopics order, then tf, log and video.
std::span<const ChannelSpec> AllChannelSpecs();
const ChannelSpec& SpecOf(wire::TopicId topic);
// foxglove.FrameTransforms of the arm links, computed from joint state: "/<robot>/tf".
const ChannelSpec& TransformsSpec();
// foxglove.Log for faults: "/<robot>/log".
const ChannelSpec& LogSpec();
// foxglove.CompressedVideo of the robot's camera, from its CameraFrame samples:
// "/<robot>/video" (recorded and served instead of the camera_frame channel).
const ChannelSpec& VideoSpec();

// "/" + robot_id + "/" + spec.suffix, e.g. "/arm1/joint_state".
std::string ChannelName(std::string_view robot_id, const ChannelSpec& spec);

struct ParsedChannel {
  std::string robot_id;
  const ChannelSpec* spec = nullptr;
};
// The inverse of ChannelName; empty for a channel handpick does not produce.
std::optional<ParsedChannel> ParseChannelName(std::string_view channel);

}  // namespace handpick::telemetry
