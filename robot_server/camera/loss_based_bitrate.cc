#include "robot_server/camera/loss_based_bitrate.h"

#include <algorithm>
#include <cmath>

namespace handpick::camera {
namespace {

// Growth is capped per report so a viewer that reported nothing for a while (a cut link,
// a tab in the background) does not jump to max_kbps on its first report back.
constexpr double kLongestGrowthSeconds = 2.0;

}  // namespace

LossBasedBitrate::LossBasedBitrate(BitrateLimits limits)
    : limits_(limits), rate_kbps_(static_cast<double>(limits.max_kbps)) {}

int LossBasedBitrate::OnReport(const ReceiverReport& report, Clock::time_point now) {
  const double since_s =
      last_report_ ? std::chrono::duration<double>(now - *last_report_).count() : 0.0;
  last_report_ = now;
  const double loss = std::clamp(report.fraction_lost, 0.0, 1.0);
  if (loss > kDecreaseAbove) {
    rate_kbps_ *= 1.0 - 0.5 * loss;
  } else if (loss < kIncreaseBelow) {
    rate_kbps_ *= std::pow(1.0 + kIncreasePerSecond, std::min(since_s, kLongestGrowthSeconds));
  }
  rate_kbps_ = std::clamp(rate_kbps_, static_cast<double>(limits_.min_kbps),
                          static_cast<double>(limits_.max_kbps));
  return kbps();
}

int SharedEncoderBitrate::Update(const std::vector<ViewerReport>& viewers,
                                 LossBasedBitrate::Clock::time_point now) {
  std::map<std::uint64_t, PerViewer> kept;
  std::optional<int> lowest_heard;
  for (const ViewerReport& viewer : viewers) {
    auto it = viewers_.find(viewer.viewer_id);
    PerViewer state =
        it != viewers_.end() ? it->second : PerViewer{LossBasedBitrate(limits_), 0, now};
    if (viewer.sequence != state.sequence) {
      state.rate.OnReport(viewer.report, now);
      state.sequence = viewer.sequence;
      state.heard = now;
    }
    if (now - state.heard <= kSilentViewerAfter)
      lowest_heard = std::min(lowest_heard.value_or(limits_.max_kbps), state.rate.kbps());
    kept.insert_or_assign(viewer.viewer_id, state);
  }
  viewers_ = std::move(kept);
  if (viewers_.empty()) {
    kbps_ = limits_.max_kbps;
  } else if (lowest_heard) {
    kbps_ = *lowest_heard;
  }
  return kbps_;
}

}  // namespace handpick::camera
