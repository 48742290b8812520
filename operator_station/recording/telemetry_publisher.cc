#include "operator_station/recording/telemetry_publisher.h"

#include "operator_station/monitor/topic_dispatch.h"
#include "shared/dds/writer.h"
#include "shared/telemetry/telemetry_convert.h"

namespace handpick::recording {
namespace {

// The protobuf mirror of each wire type, for the generic writer below.
template <class T>
struct MirrorOf;
template <>
struct MirrorOf<handpick_TargetPose> {
  using type = telemetry::TargetPose;
};
template <>
struct MirrorOf<handpick_GestureEvent> {
  using type = telemetry::GestureEvent;
};
template <>
struct MirrorOf<handpick_OperatorCommand> {
  using type = telemetry::OperatorCommand;
};
template <>
struct MirrorOf<handpick_HandFrameSample> {
  using type = telemetry::HandFrameSample;
};
template <>
struct MirrorOf<handpick_JointState> {
  using type = telemetry::JointState;
};
template <>
struct MirrorOf<handpick_RobotStatus> {
  using type = telemetry::RobotStatus;
};
template <>
struct MirrorOf<handpick_HarvestEvent> {
  using type = telemetry::HarvestEvent;
};
template <>
struct MirrorOf<handpick_Fault> {
  using type = telemetry::Fault;
};

}  // namespace

class TelemetryPublisher::TopicWriter {
 public:
  virtual ~TopicWriter() = default;
  virtual PublishResult Publish(std::string_view data, dds::Status& error) = 0;
};

namespace {

template <class T>
class TypedWriter final : public TelemetryPublisher::TopicWriter {
 public:
  explicit TypedWriter(const dds::Participant& participant) : writer_(participant) {}

  PublishResult Publish(std::string_view data, dds::Status& error) override {
    if (!message_.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
      return PublishResult::kUndecodable;
    }
    telemetry::FromProto(message_, &sample_);
    const dds::Status status = writer_.Write(sample_);
    if (status.ok()) return PublishResult::kPublished;
    error = status;
    return PublishResult::kWriteFailed;
  }

 private:
  dds::Writer<T> writer_;
  typename MirrorOf<T>::type message_;
  T sample_{};
};

}  // namespace

TelemetryPublisher::TelemetryPublisher(const dds::Participant& participant,
                                       std::span<const monitor::TopicId> topics) {
  for (monitor::TopicId topic : topics) {
    writers_[static_cast<std::size_t>(topic)] =
        monitor::VisitTopicType(topic, [&]<class T>(std::type_identity<T>) {
          return std::unique_ptr<TopicWriter>(std::make_unique<TypedWriter<T>>(participant));
        });
  }
}

TelemetryPublisher::~TelemetryPublisher() = default;

bool TelemetryPublisher::Publishes(monitor::TopicId topic) const {
  return writers_[static_cast<std::size_t>(topic)] != nullptr;
}

PublishResult TelemetryPublisher::Publish(monitor::TopicId topic, std::string_view data) {
  TopicWriter* writer = writers_[static_cast<std::size_t>(topic)].get();
  if (writer == nullptr) return PublishResult::kWriteFailed;
  return writer->Publish(data, last_error_);
}

}  // namespace handpick::recording
