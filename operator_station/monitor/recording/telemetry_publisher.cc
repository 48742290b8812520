#include "operator_station/monitor/recording/telemetry_publisher.h"

#include "shared/dds/writer.h"
#include "shared/telemetry/telemetry_convert.h"
#include "shared/wire/topic_dispatch.h"

namespace handpick::recording {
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
  telemetry::ProtoMirrorOf<T> message_;
  T sample_{};
};

// Camera frames are recorded once, as foxglove.CompressedVideo on "/<robot>/video"
// (telemetry_tap.h), so they are replayed from it, numbered in replay order.
class VideoFrameWriter final : public TelemetryPublisher::TopicWriter {
 public:
  explicit VideoFrameWriter(const dds::Participant& participant) : writer_(participant) {}

  PublishResult Publish(std::string_view data, dds::Status& error) override {
    if (!message_.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
      return PublishResult::kUndecodable;
    }
    telemetry::CameraFrameFromVideo(message_, seq_++, &sample_);
    const dds::Status status = writer_.Write(sample_);
    if (status.ok()) return PublishResult::kPublished;
    error = status;
    return PublishResult::kWriteFailed;
  }

 private:
  dds::Writer<handpick_CameraFrame> writer_;
  foxglove::CompressedVideo message_;
  handpick_CameraFrame sample_{};
  std::uint64_t seq_ = 0;
};

}  // namespace

TelemetryPublisher::TelemetryPublisher(const dds::Participant& participant,
                                       std::span<const wire::TopicId> topics) {
  for (wire::TopicId topic : topics) {
    if (topic == wire::TopicId::kCameraFrame) {
      writers_[static_cast<std::size_t>(topic)] = std::make_unique<VideoFrameWriter>(participant);
      continue;
    }
    writers_[static_cast<std::size_t>(topic)] =
        wire::VisitTopicType(topic, [&]<class T>(std::type_identity<T>) {
          return std::unique_ptr<TopicWriter>(std::make_unique<TypedWriter<T>>(participant));
        });
  }
}

TelemetryPublisher::~TelemetryPublisher() = default;

bool TelemetryPublisher::Publishes(wire::TopicId topic) const {
  return writers_[static_cast<std::size_t>(topic)] != nullptr;
}

PublishResult TelemetryPublisher::Publish(wire::TopicId topic, std::string_view data) {
  TopicWriter* writer = writers_[static_cast<std::size_t>(topic)].get();
  if (writer == nullptr) return PublishResult::kWriteFailed;
  return writer->Publish(data, last_error_);
}

}  // namespace handpick::recording
