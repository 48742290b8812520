// Typed reader of one wire-contract topic that takes into buffers preallocated at
// construction. Every type of the contract has only fixed-size members (bounded strings are
// char arrays, arrays are fixed), so Take() does not allocate in steady state and never
// throws. For a type with unbounded members Cyclone would allocate and reuse their contents
// inside these buffers; they are freed once, when the reader is destroyed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "shared/dds/endpoint.h"
#include "shared/dds/topic_traits.h"

namespace handpick::dds {

struct ReaderOptions {
  // Only samples of this robot enter the reader ("" = every robot). Filtered in Cyclone
  // before the history, so other robots' samples never displace this robot's.
  std::string robot_id{};
  // Most samples one Take() returns; the buffers are allocated once for this many.
  std::size_t max_samples_per_take = 16;
  // Default: QosFor(TopicTraits<T>::kRole) with default RoleTiming.
  std::optional<Qos> qos{};
  ReaderEvents events{};
};

// The samples of one Take(), valid until the next Take() on the same reader.
template <class T>
struct Taken {
  std::span<const T> samples;                // valid samples only, in reception order
  std::span<const dds_sample_info_t> infos;  // infos[i] describes samples[i]
  // Taken notices without data: a writer disposed an instance or every writer of it left.
  std::size_t not_alive_notices = 0;

  bool empty() const { return samples.empty(); }
  // The last sample taken, or nullptr (with a robot-filtered reader: that robot's newest).
  const T* latest() const { return samples.empty() ? nullptr : &samples.back(); }
};

template <WireType T>
class Reader {
 public:
  explicit Reader(const Participant& participant, ReaderOptions options = {})
      : endpoint_(participant, TopicTraits<T>::Descriptor(), TopicTraits<T>::kName,
                  options.robot_id, options.qos ? *options.qos : QosFor(TopicTraits<T>::kRole),
                  std::move(options.events)),
        samples_(std::max<std::size_t>(options.max_samples_per_take, 1)),
        infos_(samples_.size()),
        pointers_(samples_.size()) {
    static_assert(offsetof(T, robot_id) == 0, "the robot filter expects robot_id first");
    for (std::size_t i = 0; i < samples_.size(); ++i) pointers_[i] = &samples_[i];
  }
  ~Reader() {
    for (T& sample : samples_)
      dds_sample_free(&sample, TopicTraits<T>::Descriptor(), DDS_FREE_CONTENTS);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Reader(Reader&&) = delete;  // the buffers' addresses are handed to Cyclone
  Reader& operator=(Reader&&) = delete;

  // Takes what has arrived (up to max_samples_per_take); an empty result is not an error.
  Result<Taken<T>> Take() {
    const auto capacity = static_cast<std::uint32_t>(samples_.size());
    const dds_return_t n =
        dds_take(endpoint_.handle(), pointers_.data(), infos_.data(), capacity, capacity);
    if (n < 0) return Status(n, "dds_take", TopicTraits<T>::kName);
    return KeepValid(static_cast<std::size_t>(n));
  }

  Result<dds_requested_deadline_missed_status_t> DeadlineMissed() const {
    return endpoint_.DeadlineMissed();
  }
  Result<dds_liveliness_changed_status_t> Liveliness() const { return endpoint_.Liveliness(); }
  Result<dds_subscription_matched_status_t> Matched() const { return endpoint_.Matched(); }
  Result<dds_requested_incompatible_qos_status_t> IncompatibleQos() const {
    return endpoint_.IncompatibleQos();
  }
  Status WaitForMatched(std::uint32_t writers, std::chrono::milliseconds timeout) const {
    return endpoint_.WaitForMatched(writers, timeout);
  }

  dds_entity_t handle() const { return endpoint_.handle(); }
  static constexpr const char* topic_name() { return TopicTraits<T>::kName; }

 private:
  // Moves the samples with valid_data to the front (swapping, so buffer ownership of any
  // heap contents stays one-to-one) and counts the data-less notices.
  Taken<T> KeepValid(std::size_t taken) {
    std::size_t valid = 0;
    for (std::size_t i = 0; i < taken; ++i) {
      if (!infos_[i].valid_data) continue;
      if (i != valid) {
        std::swap(samples_[valid], samples_[i]);
        std::swap(infos_[valid], infos_[i]);
      }
      ++valid;
    }
    return Taken<T>{std::span<const T>(samples_.data(), valid),
                    std::span<const dds_sample_info_t>(infos_.data(), valid), taken - valid};
  }

  ReaderEndpoint endpoint_;
  std::vector<T> samples_;
  std::vector<dds_sample_info_t> infos_;
  std::vector<void*> pointers_;
};

}  // namespace handpick::dds
