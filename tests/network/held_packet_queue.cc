#include "tests/network/held_packet_queue.h"

#include <algorithm>
#include <cmath>

namespace handpick::network_testing {
namespace {

// The heap's storage reserved up front, so holding a packet never reallocates.
template <class Heap>
Heap ReservedHeap(std::size_t capacity) {
  typename Heap::container_type storage;
  storage.reserve(capacity);
  return Heap(typename Heap::value_compare(), std::move(storage));
}

}  // namespace

HeldPacketQueue::HeldPacketQueue(const DelaySpec& spec, std::size_t capacity)
    : capacity_(capacity),
      random_(spec.seed),
      delay_ms_(std::max(0.0, spec.mean_ms - spec.jitter_ms), spec.mean_ms + spec.jitter_ms),
      ramp_ms_per_s_(spec.ramp_ms_per_s),
      heap_(ReservedHeap<decltype(heap_)>(capacity)) {}

std::int64_t HeldPacketQueue::DrawDelayUs(std::int64_t now_us) {
  if (first_hold_us_ < 0) first_hold_us_ = now_us;
  const double ramp_ms = ramp_ms_per_s_ * static_cast<double>(now_us - first_hold_us_) / 1e6;
  const double delay_ms = delay_ms_(random_) + ramp_ms;
  delay_sum_ms_ += delay_ms;
  max_delay_ms_ = std::max(max_delay_ms_, delay_ms);
  return std::llround(delay_ms * 1000.0);
}

bool HeldPacketQueue::Hold(std::uint32_t id, std::int64_t now_us) {
  if (heap_.size() >= capacity_) return false;
  heap_.push(Held{now_us + DrawDelayUs(now_us), id});
  ++total_held_;
  return true;
}

std::optional<std::int64_t> HeldPacketQueue::NextReleaseUs() const {
  if (heap_.empty()) return std::nullopt;
  return heap_.top().release_us;
}

std::size_t HeldPacketQueue::PopDue(std::int64_t now_us, std::vector<std::uint32_t>* out) {
  std::size_t released = 0;
  while (!heap_.empty() && heap_.top().release_us <= now_us) {
    out->push_back(heap_.top().id);
    heap_.pop();
    ++released;
  }
  return released;
}

std::size_t HeldPacketQueue::PopAll(std::vector<std::uint32_t>* out) {
  return PopDue(INT64_MAX, out);
}

double HeldPacketQueue::mean_delay_ms() const {
  return total_held_ == 0 ? 0.0 : delay_sum_ms_ / static_cast<double>(total_held_);
}

}  // namespace handpick::network_testing
