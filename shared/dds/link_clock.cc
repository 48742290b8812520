#include "shared/dds/link_clock.h"

#include <algorithm>
#include <chrono>

namespace handpick::dds {
namespace {
// Two readings of one monotonic clock a few µs apart can come out in either order on some
// boards; a round trip more negative than this is a corrupt echo, not a fast link.
constexpr std::int64_t kReadingToleranceUs = 50;
// Stamps beyond 2^61 µs (73,000 years) are corrupt or hostile; below it no sum or difference
// of the arithmetic here can overflow.
constexpr std::int64_t kLargestStampUs = std::int64_t{1} << 61;
bool Sane(std::int64_t t) { return t > 0 && t <= kLargestStampUs; }

// Moves on to a new half-window bucket when the current one is full; a bucket older than a
// whole window is dropped too.
template <class Window>
void StartNewBucket(Window* window, std::int64_t now_us, std::int64_t half_window_us) {
  const std::int64_t since = now_us - window->bucket_start_us;
  if (window->started && since >= 0 && since < half_window_us) return;
  const bool previous_still_in_window = window->started && since >= 0 && since < 2 * half_window_us;
  window->previous = previous_still_in_window ? window->current : decltype(window->current){};
  window->current = {};
  window->bucket_start_us = now_us;
  window->started = true;
}
}  // namespace

std::int64_t MonotonicMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

LinkClock::LinkClock(std::int64_t window_us)
    : half_window_us_(std::max<std::int64_t>(window_us / 2, 1)) {}

void LinkClock::AddExchange(std::int64_t t1, std::int64_t t2, std::int64_t t3, std::int64_t t4) {
  if (!Sane(t1) || !Sane(t2) || !Sane(t3) || !Sane(t4)) return;
  const std::int64_t round_trip = (t4 - t1) - (t3 - t2);
  if (round_trip < -kReadingToleranceUs) return;
  const Best exchange{true, ((t2 - t1) + (t3 - t4)) / 2, std::max<std::int64_t>(round_trip, 0), t4};
  latest_round_trip_us_ = exchange.round_trip_us;
  StartNewBucket(&exchanges_, t4, half_window_us_);
  if (!exchanges_.current.valid || exchange.round_trip_us <= exchanges_.current.round_trip_us) {
    exchanges_.current = exchange;
  }
  Choose(t4);
}

// The better bound as of `own_now_us`: half the round trip plus the drift since; an old fast
// exchange can be worse than a newer slower one.
void LinkClock::Choose(std::int64_t own_now_us) {
  const Best& a = exchanges_.current;
  const Best& b = exchanges_.previous;
  const auto bound = [own_now_us](const Best& e) {
    return static_cast<double>(e.round_trip_us) / 2 +
           static_cast<double>(own_now_us - e.at_us) * kDriftPerSecond;
  };
  if (a.valid && b.valid) {
    best_ = bound(a) <= bound(b) ? a : b;
  } else {
    best_ = a.valid ? a : b;
  }
}

LinkEstimate LinkClock::Estimate(std::int64_t own_now_us) const {
  if (!best_.valid) return {};
  const auto age_us = static_cast<double>(std::max<std::int64_t>(own_now_us - best_.at_us, 0));
  const auto drift_us = static_cast<std::int64_t>(age_us * kDriftPerSecond);
  return {true, best_.offset_us, best_.round_trip_us / 2 + drift_us, best_.round_trip_us};
}

void LinkClock::AddOneWay(std::int64_t peer_send_us, std::int64_t own_receive_us) {
  if (!Sane(peer_send_us) || !Sane(own_receive_us)) return;
  StartNewBucket(&one_way_, own_receive_us, half_window_us_);
  const std::int64_t delay = own_receive_us - peer_send_us;
  if (!one_way_.current.valid || delay < one_way_.current.delay_us) {
    one_way_.current = {true, delay};
  }
}

std::int64_t LinkClock::OneWayExcessUs(std::int64_t peer_send_us,
                                       std::int64_t own_receive_us) const {
  const Delay& a = one_way_.current;
  const Delay& b = one_way_.previous;
  if ((!a.valid && !b.valid) || !Sane(peer_send_us) || !Sane(own_receive_us)) return -1;
  const std::int64_t fastest =
      a.valid && b.valid ? std::min(a.delay_us, b.delay_us) : (a.valid ? a.delay_us : b.delay_us);
  return std::max<std::int64_t>(own_receive_us - peer_send_us - fastest, 0);
}

void LinkClock::Reset() {
  exchanges_ = {};
  best_ = {};
  one_way_ = {};
  latest_round_trip_us_ = -1;
}

}  // namespace handpick::dds
