// Filters applied one after the other: the output of each stage is the input of the next.
// The chain is itself a PositionFilter, so it guards its input once and resets all stages; a
// stage that starts a new segment (the speed gate accepting a relocation) restarts the stages
// after it.
#pragma once

#include <memory>
#include <vector>

#include "shared/hand/position_filter.h"

namespace handpick::hand {

class FilterChain final : public PositionFilter {
 public:
  // An empty chain passes positions through unchanged.
  explicit FilterChain(std::vector<std::unique_ptr<PositionFilter>> stages);

  std::size_t stage_count() const { return stages_.size(); }

 protected:
  Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                       const Eigen::Vector3d& position_mm) override;
  void ResetState() override;

 private:
  // Resets the stages after `stage` (it started a new segment: see StartedNewSegment).
  void RestartAfter(std::size_t stage);

  std::vector<std::unique_ptr<PositionFilter>> stages_;
};

}  // namespace handpick::hand
