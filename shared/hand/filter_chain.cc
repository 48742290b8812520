#include "shared/hand/filter_chain.h"

namespace handpick::hand {

FilterChain::FilterChain(std::vector<std::unique_ptr<PositionFilter>> stages)
    : stages_(std::move(stages)) {}

Eigen::Vector3d FilterChain::Step(std::int64_t timestamp_us, double /*dt_s*/,
                                  const Eigen::Vector3d& position_mm) {
  Eigen::Vector3d value_mm = position_mm;
  for (std::size_t i = 0; i < stages_.size(); ++i) {
    // Input is already finite and newer, so every stage accepts it and has an output.
    value_mm = stages_[i]->Filter(timestamp_us, value_mm).position_mm.value_or(value_mm);
    if (stages_[i]->StartedNewSegment()) RestartAfter(i);
  }
  return value_mm;
}

void FilterChain::RestartAfter(std::size_t stage) {
  for (std::size_t i = stage + 1; i < stages_.size(); ++i) stages_[i]->Reset();
}

void FilterChain::ResetState() {
  for (const auto& stage : stages_) stage->Reset();
}

}  // namespace handpick::hand
