#include "operator_station/monitor/recording/telemetry_publisher.h"

#include <optional>

#include "shared/dds/writer.h"
#include "shared/telemetry/foxglove_convert.h"
#include "shared/wire/proto_mirror.h"
#include "shared/wire/topic_dispatch.h"

namespace handpick::recording {
class TelemetryPublisher::TopicWriter {
 public:
  virtual ~TopicWriter() = default;
  virtual PublishResult Publish(std::string_view data, dds::Status& error) = 0;
};

namespace {

// The recorded message of a topic back to its wire sample: its protobuf mirror.
struct FromMirror {
  template <class Message, class T>
  void operator()(const Message& message, T* sample) {
    wire::FromProto(message, sample);
  }
};

// Camera frames are recorded once, as foxglove.CompressedVideo on "/<robot>/video"
// (telemetry_tap.h), so they are replayed from it, numbered in replay order.
struct FromVideo {
  std::uint64_t seq = 0;
  void operator()(const foxglove::CompressedVideo& message, handpick_CameraFrame* sample) {
    telemetry::CameraFrameFromVideo(message, seq++, sample);
  }
};

template <class T, class Message = wire::ProtoMirrorOf<T>, class Conversion = FromMirror>
class TypedWriter final : public TelemetryPublisher::TopicWriter {
 public:
  explicit TypedWriter(const dds::Participant& participant) : writer_(participant) {
    if (dds::WatchersReadACopy(kRole)) {
      watchers_.emplace(participant, dds::WriterOptions{.qos = dds::WatcherQos(kRole)});
    }
  }

  PublishResult Publish(std::string_view data, dds::Status& error) override {
    if (!message_.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
      return PublishResult::kUndecodable;
    }
    convert_(message_, &sample_);
    dds::Status status = writer_.Write(sample_);
    if (status.ok() && watchers_) status = watchers_->Write(sample_);
    if (status.ok()) return PublishResult::kPublished;
    error = status;
    return PublishResult::kWriteFailed;
  }

 private:
  static constexpr dds::Role kRole = dds::TopicTraits<T>::kRole;

  dds::Writer<T> writer_;                   // what a robot or station on the domain reads
  std::optional<dds::Writer<T>> watchers_;  // what monitors read: the watchers' partition
  Message message_;
  Conversion convert_;
  T sample_{};
};

using VideoFrameWriter = TypedWriter<handpick_CameraFrame, foxglove::CompressedVideo, FromVideo>;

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
