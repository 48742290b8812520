// How the other machine's monotonic clock relates to this one's, from the echo exchange the
// streams carry (NTP's on-wire method, RFC 5905 §8): this side sent at t1 (its own clock), the
// peer took that sample at t2 and sent its next one, carrying the echo, at t3 (the peer's
// clock), and this side took that one at t4. Then
//   round trip  δ = (t4 − t1) − (t3 − t2)
//   offset      θ = ((t2 − t1) + (t3 − t4)) / 2      (peer clock minus own clock)
// and θ is right within ±δ/2 whatever the asymmetry of the two directions. The exchange with
// the smallest round trip in the last window gives the estimate (the one that queued least);
// the window lets it follow a drift between the two clocks' rates. Nothing here reads a clock:
// the caller passes the times, so every rule is tested alone. No allocation.
#pragma once

#include <cstdint>

namespace handpick::dds {

// The monotonic clock (CLOCK_MONOTONIC) in µs, the unit of every *_mono_us field on the wire.
std::int64_t MonotonicMicros();

struct LinkEstimate {
  bool valid = false;               // false until one exchange completed in the window
  std::int64_t offset_us = 0;       // peer clock minus own clock
  std::int64_t uncertainty_us = 0;  // ± bound of offset_us: half the round trip, plus drift
  std::int64_t round_trip_us = 0;   // of the exchange behind the estimate (network only)
};

class LinkClock {
 public:
  // Crystal oscillators of boards without a clock discipline stay within this rate difference.
  static constexpr double kDriftPerSecond = 200e-6;

  explicit LinkClock(std::int64_t window_us = 30'000'000);

  // One complete exchange (see above). Ignored when its round trip is negative beyond what
  // clock reading granularity explains, or when a stamp is missing (0) or beyond any real
  // clock (corrupt or hostile, and arithmetic on it could overflow).
  void AddExchange(std::int64_t t1_own_send, std::int64_t t2_peer_receive,
                   std::int64_t t3_peer_send, std::int64_t t4_own_receive);

  // One sample the peer stamped `peer_send_us` and this side took at `own_receive_us`: the
  // fallback before an exchange completes (see OneWayExcessUs).
  void AddOneWay(std::int64_t peer_send_us, std::int64_t own_receive_us);

  // The estimate as of `own_now_us` (its uncertainty grows with the exchange's age).
  LinkEstimate Estimate(std::int64_t own_now_us) const;

  // `peer_us` on this side's clock; needs a valid estimate.
  std::int64_t ToOwn(std::int64_t peer_us) const { return peer_us - best_.offset_us; }

  // How much longer than the fastest delivery of the window a sample stamped `peer_send_us`
  // and taken at `own_receive_us` took: the one-way delay it queued beyond the best, without
  // any offset (the difference of two readings of the same pair of clocks). A lower bound of
  // its age on the link; -1 before any sample.
  std::int64_t OneWayExcessUs(std::int64_t peer_send_us, std::int64_t own_receive_us) const;

  // The newest exchange's round trip, or -1: what the link does now, for display.
  std::int64_t latest_round_trip_us() const { return latest_round_trip_us_; }

  // Forget everything (a new session of the peer: a new clock, perhaps a new machine).
  void Reset();

 private:
  struct Best {
    bool valid = false;
    std::int64_t offset_us = 0;
    std::int64_t round_trip_us = 0;
    std::int64_t at_us = 0;  // own clock, for the drift allowance
  };
  // Minimum over a sliding window as the better of two half-window buckets.
  template <class Value>
  struct WindowMin {
    Value current{}, previous{};
    std::int64_t bucket_start_us = 0;
    bool started = false;
  };
  void Choose(std::int64_t own_now_us);

  std::int64_t half_window_us_;
  WindowMin<Best> exchanges_;
  Best best_;
  // One-way delay (own receive − peer send) minima, offset included.
  struct Delay {
    bool valid = false;
    std::int64_t delay_us = 0;
  };
  WindowMin<Delay> one_way_;
  std::int64_t latest_round_trip_us_ = -1;
};

}  // namespace handpick::dds
