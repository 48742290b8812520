// Outlier (speed) gate: a palm sample that implies a speed above the limit from the last
// accepted sample is a tracking glitch (the tracker briefly places the palm somewhere else);
// it is replaced by the last accepted position and counted. When the jump persists past
// max_rejected_frames samples in a row it is a real relocation: the new position is accepted
// as the start of a new segment, and a FilterChain restarts the stages after the gate there,
// as on a hand re-acquisition, so none of them smears or overshoots the jump (the robot's
// motion limiter bounds the arm's speed toward the new target).
#pragma once

#include <cstdint>

#include "shared/hand/position_filter.h"

namespace handpick::hand {

struct SpeedGateParams {
  double max_speed_mm_s = 3000;           // about the fastest deliberate hand movement
  std::uint32_t max_rejected_frames = 3;  // glitches up to this long are removed
};

class SpeedGateFilter final : public PositionFilter {
 public:
  explicit SpeedGateFilter(const SpeedGateParams& params) : params_(params) {}

  bool StartedNewSegment() const override { return started_segment_; }

  // Samples replaced because they were too fast, and jumps accepted as relocations, since
  // construction (resets do not clear them).
  std::uint64_t rejected_too_fast() const { return rejected_too_fast_; }
  std::uint64_t relocations() const { return relocations_; }

 protected:
  Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                       const Eigen::Vector3d& position_mm) override;
  void ResetState() override;

 private:
  Eigen::Vector3d Accept(std::int64_t timestamp_us, const Eigen::Vector3d& position_mm);

  SpeedGateParams params_;
  bool has_accepted_ = false;
  std::int64_t accepted_timestamp_us_ = 0;
  Eigen::Vector3d accepted_mm_ = Eigen::Vector3d::Zero();
  std::uint32_t consecutive_rejections_ = 0;
  bool started_segment_ = false;
  std::uint64_t rejected_too_fast_ = 0;
  std::uint64_t relocations_ = 0;
};

}  // namespace handpick::hand
