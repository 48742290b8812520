// TelemetryTap: subscribes to every handpick topic (every robot, or one) on a participant and
// hands each sample to a callback as a channel name, schema and serialized protobuf, plus the
// derived "/<robot>/tf" link transforms (when given the arm; frames "<robot>/base" ...) and
// "/<robot>/log" fault log, and each camera frame as "/<robot>/video" (foxglove.CompressedVideo,
// frame "<robot>/camera", stamped with the capture time) instead of its camera_frame channel. The
// MCAP recorder and the Foxglove bridge both use it. Single-threaded: the owner calls Poll() in its
// loop; conversions and serialization reuse buffers (no allocation in steady state except the first
// sample of a new robot).
#pragma once

#include <google/protobuf/message.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foxglove/CompressedVideo.pb.h"
#include "foxglove/FrameTransforms.pb.h"
#include "foxglove/Log.pb.h"
#include "shared/dds/participant.h"
#include "shared/dds/qos.h"
#include "shared/dds/wait_set.h"
#include "shared/kinematics/arm_model.h"
#include "shared/telemetry/telemetry_channels.h"

namespace handpick::telemetry {

// One message for a channel; every view is valid only during the callback.
struct TapMessage {
  const ChannelSpec& spec;
  std::string_view channel;  // "/arm1/joint_state"
  std::string_view robot_id;
  std::int64_t log_time_ns;      // when the tap took it (wall clock, Unix epoch)
  std::int64_t publish_time_ns;  // the writer's DDS source timestamp
  std::string_view data;         // the serialized protobuf of `message`
  const google::protobuf::Message& message;
};

using TapCallback = std::function<void(const TapMessage&)>;

struct TapOptions {
  std::string robot_id{};  // "" = every robot on the domain
  // Reader QoS per role; empty = dds::QosFor(role). A monitor passes its passive QoS.
  std::function<dds::Qos(dds::Role)> reader_qos{};
  // When set, every joint state also yields foxglove.FrameTransforms on "/<robot>/tf".
  std::optional<kinematics::ArmModel> arm{};
  // Every fault also yields a foxglove.Log on "/<robot>/log".
  bool fault_logs = true;
  std::size_t max_samples_per_take = 64;
};

class TelemetryTap {
 public:
  // Creates the eight readers (start-up; throws dds::DdsError).
  TelemetryTap(const dds::Participant& participant, TapOptions options, TapCallback callback);
  TelemetryTap(const TelemetryTap&) = delete;
  TelemetryTap& operator=(const TelemetryTap&) = delete;

  // Waits up to `timeout` for data on any topic, then delivers everything that arrived.
  dds::Status Poll(std::chrono::nanoseconds timeout);
  // Delivers what has arrived without waiting.
  dds::Status Drain();

  std::uint64_t messages_delivered() const { return delivered_; }

 private:
  struct RobotChannels {
    std::string robot_id;
    std::string frame_prefix;        // "arm1/": link frames are "arm1/base", "arm1/link1", ...
    std::vector<std::string> names;  // indexed like AllChannelSpecs()
  };

  void OnSample(const TakenSample& sample);
  void EmitDerived(const TakenSample& sample, std::int64_t log_time_ns);
  void Emit(const ChannelSpec& spec, std::string_view robot_id, std::int64_t log_time_ns,
            std::int64_t publish_time_ns, const google::protobuf::Message& message);
  RobotChannels& ChannelsOf(std::string_view robot_id);

  TapOptions options_;
  TapCallback callback_;
  std::vector<std::unique_ptr<TopicReader>> readers_;
  dds::WaitSet waitset_;
  SampleSink sink_;
  std::vector<RobotChannels> robots_;
  std::string buffer_;
  foxglove::FrameTransforms transforms_;
  foxglove::Log log_;
  foxglove::CompressedVideo video_;
  std::int64_t now_ns_ = 0;
  std::uint64_t delivered_ = 0;
};

}  // namespace handpick::telemetry
