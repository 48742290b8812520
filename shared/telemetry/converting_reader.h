// The TopicReader of one wire type T: a dds::Reader<T> plus the reused protobuf message P.
#pragma once

#include <memory>

#include "shared/dds/reader.h"
#include "shared/dds/text_field.h"
#include "shared/telemetry/topic_reader.h"
#include "shared/wire/proto_mirror.h"

namespace handpick::telemetry {

template <class T, class P>
class ConvertingReader final : public TopicReader {
 public:
  ConvertingReader(wire::TopicId topic, const dds::Participant& participant,
                   const TopicReaderOptions& options)
      : topic_(topic),
        max_samples_per_take_(options.max_samples_per_take),
        reader_(participant, {.robot_id = options.robot_id,
                              .max_samples_per_take = options.max_samples_per_take,
                              .qos = options.qos}) {}

  wire::TopicId topic() const override { return topic_; }
  dds_entity_t handle() const override { return reader_.handle(); }

  dds::Status Drain(const SampleSink& sink) override {
    for (;;) {
      const auto taken = reader_.Take();
      if (!taken.ok()) return taken.status();
      for (std::size_t i = 0; i < taken->samples.size(); ++i) {
        const T& sample = taken->samples[i];
        wire::ToProtoInto(sample, &message_);
        sink(TakenSample{topic_, dds::TextOf(sample.robot_id), taken->infos[i].source_timestamp,
                         message_, &sample});
      }
      // A full batch may mean more is waiting; a short one means the reader is empty.
      if (taken->samples.size() + taken->not_alive_notices < max_samples_per_take_) return {};
    }
  }

 private:
  wire::TopicId topic_;
  std::size_t max_samples_per_take_;
  dds::Reader<T> reader_;
  P message_;
};

template <class T, class P>
std::unique_ptr<TopicReader> MakeConvertingReader(wire::TopicId topic,
                                                  const dds::Participant& participant,
                                                  const TopicReaderOptions& options) {
  return std::make_unique<ConvertingReader<T, P>>(topic, participant, options);
}

}  // namespace handpick::telemetry
