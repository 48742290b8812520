// The console's live model of one robot and its station, fed with DDS samples and turned into
// the JSON snapshots the page draws: hand, mapped target, joints and their last minute, mode,
// harvest phase, faults, link, latency, fruit count, the camera, and the recent commands and robot
// events. Pure (no I/O, no clock: times are passed in, wall-clock microseconds); not thread-safe.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/console/camera_view.h"
#include "operator_station/console/joint_history.h"
#include "operator_station/console/session_tally.h"
#include "shared/stats/sample_stats.h"
#include "shared/wire/sample_check.h"

namespace handpick::console {

class ConsoleState {
 public:
  ConsoleState();

  void OnHandFrame(const handpick_HandFrameSample& sample, std::int64_t now_us);
  void OnTarget(const handpick_TargetPose& sample, std::int64_t now_us);
  void OnGesture(const handpick_GestureEvent& sample);
  void OnCommand(const handpick_OperatorCommand& sample);
  void OnJointState(const handpick_JointState& sample, std::int64_t now_us);
  void OnRobotStatus(const handpick_RobotStatus& sample, std::int64_t now_us);
  void OnHarvestEvent(const handpick_HarvestEvent& sample);
  void OnFault(const handpick_Fault& sample);
  // False for a robot sample that cannot be believed (NaN, impossible values, unknown enums,
  // unprintable text, another wire version): the caller drops it and the snapshot shows a
  // fault saying why, so garbage never reaches the page.
  template <class T>
  bool Believe(const T& sample, std::int64_t now_us) {
    return refused_.Admit(sample, now_us);
  }
  void OnCameraStatus(const handpick_CameraStatus& sample, std::int64_t now_us) {
    camera_.OnCameraStatus(sample, now_us);
  }

  // The page's "state" message at `now_us`, with the plot points newer than `plot_since_us`.
  nlohmann::json Snapshot(std::int64_t now_us, std::int64_t plot_since_us) const;
  // Every plot point of the last minute, for a page that just connected.
  nlohmann::json PlotHistory() const;
  // Time of the newest plot point (0 = none yet).
  std::int64_t newest_plot_us() const { return newest_plot_us_; }

  // How many entries the command and event logs keep.
  static constexpr std::size_t kLogEntries = 16;

 private:
  nlohmann::json HandJson(std::int64_t now_us) const;
  nlohmann::json RobotJson(std::int64_t now_us) const;
  nlohmann::json JointsJson() const;
  nlohmann::json HarvestJson() const;
  nlohmann::json CommandsJson() const;
  void NoteStatusChanges(const handpick_RobotStatus& next);
  void AddEvent(std::int64_t time_us, std::string kind, std::string text);

  std::optional<handpick_HandFrameSample> hand_;
  std::int64_t hand_received_us_ = 0;
  std::optional<handpick_TargetPose> target_;
  std::int64_t target_received_us_ = 0;
  std::optional<handpick_GestureEvent> gesture_;
  std::optional<handpick_JointState> joints_;
  std::int64_t joints_received_us_ = 0;
  std::optional<handpick_RobotStatus> status_;
  std::int64_t status_received_us_ = 0;
  CameraView camera_;

  JointHistory history_;
  std::int64_t newest_plot_us_ = 0;
  std::uint64_t last_latency_seq_ = 0;
  double last_latency_ms_ = 0;
  double last_latency_uncertainty_ms_ = 0;  // ± of last_latency_ms_
  stats::RecentSamples recent_latency_ms_{256};

  std::deque<handpick_OperatorCommand> commands_;
  std::deque<nlohmann::json> events_;
  // Active faults by (code, joint index), with their text.
  std::map<std::pair<int, int>, handpick_Fault> active_faults_;
  wire::RefusedSamples refused_;

  std::uint32_t picks_completed_ = 0;
  double pick_s_total_ = 0;
  std::int64_t tracking_since_us_ = 0;  // first status seen with tracking on
  std::int64_t last_completed_us_ = 0;
  mutable SessionTally session_;  // its figures are cached until the next pick
};

}  // namespace handpick::console
