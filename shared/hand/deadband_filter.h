// Static deadband (seed §2.7, Table 3): per axis, the output holds while the input stays
// inside a box of the configured size centred on the output; once the input leaves the box,
// the output follows it so that the input sits on the box's edge (no jump, no drift).
#pragma once

#include "shared/hand/position_filter.h"

namespace handpick::hand {

struct DeadbandParams {
  Eigen::Vector3d size_mm{2.0, 1.9, 1.4};  // full box size along Leap x, y, z
};

class DeadbandFilter final : public PositionFilter {
 public:
  explicit DeadbandFilter(const DeadbandParams& params);

 protected:
  Eigen::Vector3d Step(std::int64_t timestamp_us, double dt_s,
                       const Eigen::Vector3d& position_mm) override;
  void ResetState() override { held_mm_.reset(); }

 private:
  Eigen::Vector3d half_size_mm_;
  std::optional<Eigen::Vector3d> held_mm_;
};

}  // namespace handpick::hand
