// Which station session a sample belongs to, without ordering sessions: a session id is random
// per station start (a station's clock may be behind its previous start's, so time cannot
// order them). Kept: the current session and the last few it replaced, so a sample of a
// replaced session (late in a burst after a station restart) is refused instead of taking over
// again. Pure, fixed size, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

namespace handpick::dds {

// A new station session id: random, never 0, below 2^51 (the robot refuses stamps beyond year
// 2100 in µs, ≈ 2^51.9, as implausible). Identity without a clock: a station restarted with
// its clock behind its last start's still gets a new session.
inline std::uint64_t NewSessionId() {
  std::random_device entropy;
  std::uniform_int_distribution<std::uint64_t> id(1, (std::uint64_t{1} << 51) - 1);
  return id(entropy);
}

class SessionHistory {
 public:
  enum class Kind { kCurrent, kNew, kReplaced };

  Kind Classify(std::uint64_t session_id) const {
    if (has_current_ && session_id == current_) return Kind::kCurrent;
    const bool replaced =
        std::find(replaced_.begin(), replaced_.end(), session_id) != replaced_.end();
    return replaced && session_id != 0 ? Kind::kReplaced : Kind::kNew;
  }

  // `session_id` becomes the current session; the one it replaces is remembered.
  void Start(std::uint64_t session_id) {
    if (has_current_) {
      replaced_[next_replaced_] = current_;
      next_replaced_ = (next_replaced_ + 1) % replaced_.size();
    }
    current_ = session_id;
    has_current_ = true;
  }

  bool has_current() const { return has_current_; }
  std::uint64_t current() const { return current_; }

 private:
  static constexpr std::size_t kReplacedKept = 8;
  std::array<std::uint64_t, kReplacedKept> replaced_{};
  std::size_t next_replaced_ = 0;
  std::uint64_t current_ = 0;
  bool has_current_ = false;
};

}  // namespace handpick::dds
