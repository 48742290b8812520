// The schedule of handpick-netem-delay: packets held for a random delay each (uniform in
// mean ± jitter, like netem's delay with jitter, so they may be reordered) and released when
// due. Pure: the caller supplies the clock (steady microseconds), so tests need no kernel.
#pragma once

#include <cstdint>
#include <optional>
#include <queue>
#include <random>
#include <vector>

namespace handpick::network_testing {

struct DelaySpec {
  double mean_ms = 30;
  double jitter_ms = 10;  // each delay is uniform in [mean - jitter, mean + jitter]
  std::uint64_t seed = 1;
  // The delay grows by this much per second from the first packet held: Wi-Fi buffering up
  // without a gap in delivery (below 1000, each packet still leaves after the one before it).
  double ramp_ms_per_s = 0;
  // When the tool stops, what it still holds leaves spread over this long (a link draining its
  // buffer at its rate) rather than all at once.
  double drain_ms = 0;
};

class HeldPacketQueue {
 public:
  // `capacity` bounds the packets held at once; Hold refuses more.
  HeldPacketQueue(const DelaySpec& spec, std::size_t capacity);

  // Holds packet `id` received at `now_us`; false when full (the caller accepts it at once).
  bool Hold(std::uint32_t id, std::int64_t now_us);
  // When the next held packet is due, or nullopt when none is held.
  std::optional<std::int64_t> NextReleaseUs() const;
  // Appends the ids due at `now_us` to `out` (earliest first); returns how many.
  std::size_t PopDue(std::int64_t now_us, std::vector<std::uint32_t>* out);
  // Appends every held id to `out` regardless of its time (shutdown); returns how many.
  std::size_t PopAll(std::vector<std::uint32_t>* out);

  std::size_t held() const { return heap_.size(); }
  std::uint64_t total_held() const { return total_held_; }
  // Mean and largest delay drawn so far, milliseconds.
  double mean_delay_ms() const;
  double max_delay_ms() const { return max_delay_ms_; }

 private:
  struct Held {
    std::int64_t release_us;
    std::uint32_t id;
    bool operator>(const Held& other) const { return release_us > other.release_us; }
  };

  std::int64_t DrawDelayUs(std::int64_t now_us);

  std::size_t capacity_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> delay_ms_;
  double ramp_ms_per_s_;
  std::int64_t first_hold_us_ = -1;
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> heap_;
  std::uint64_t total_held_ = 0;
  double delay_sum_ms_ = 0;
  double max_delay_ms_ = 0;
};

}  // namespace handpick::network_testing
