// Checks every incoming target before it may move the arm: pure functions of the sample and
// of what was accepted before, so each rule is tested alone.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <string_view>

#include "handpick/config/robot.pb.h"
#include "shared/dds/session_history.h"

namespace handpick::robot {

// A target as the robot's intake sees it, independent of the wire format.
struct TargetSample {
  std::string_view robot_id;
  std::uint32_t wire_version = 0;
  std::uint64_t session_id = 0;      // the sending station's session (random per start)
  std::uint64_t sequence = 0;
  std::int64_t source_time_us = 0;   // operator's clock
  std::int64_t capture_time_us = 0;  // station wall clock when the frame was taken, µs
  std::int64_t send_time_us = 0;     // station wall clock when the sample was written, µs
  std::int64_t hand_frame_id = 0;
  // Station monotonic stamps and the echo of the robot's newest joint state (idl comments).
  std::int64_t capture_mono_us = 0;
  std::int64_t send_mono_us = 0;
  std::int64_t echo_robot_mono_us = 0;
  std::int64_t echo_receive_mono_us = 0;
  // The target's age on the robot's clock (capture on the station -> taken here), estimated by
  // the robot's LinkClock; -1 when no estimate exists yet.
  std::int64_t age_us = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // robot base frame
  double approach_pitch_rad = 0;  // offset from arm.default_approach_pitch_deg
  double wrist_twist_rad = 0;
  bool hand_present = false;
};

enum class TargetVerdict : std::uint8_t {
  kAccept,
  kNoHand,            // the operator's hand is gone: not an error, nothing to follow
  kWrongRobot,        // addressed to another robot id
  kWireVersion,       // sent by an incompatible peer
  kNotFinite,         // NaN or infinity in a numeric field
  kOldSession,        // from a station session that a newer one replaced
  kDuplicate,         // a sequence number already accepted
  kOutOfOrder,        // older than the last accepted sequence
  kStale,             // source time too far behind the newest target seen
  kLate,              // older than safety.max_target_age_ms on the robot's clock
  kOutsideWorkspace,  // position outside the configured workspace limits
  kImplausible,       // a session, sequence, time, frame id or angle outside any real range
};

// Readable text for a verdict, e.g. "outside the workspace".
std::string_view TargetVerdictName(TargetVerdict verdict);

// True for verdicts that mean a faulty or hostile sender (reported as faults).
bool IsFaultVerdict(TargetVerdict verdict);

// True when the session, sequence, times and frame id of `sample` lie in [0, year 2100 in µs],
// a range no real station leaves, with a session id and monotonic stamps that are not 0. Refuses
// corrupt or hostile values that would otherwise pass and become history (a huge sequence or
// session id would lock out the real station).
bool IsPlausible(const TargetSample& sample);

// The same range check for the (session, sequence, time) stamp of a command or gesture, which
// the sequence gate would otherwise take as history.
bool IsPlausibleStamp(std::uint64_t session_id, std::uint64_t sequence, std::int64_t time_us);

// True when both angles of `sample` are within ±π rad; a larger one would wrap into an
// arbitrary pose instead of being refused.
bool AnglesInRange(const TargetSample& sample);

// Remembers what was accepted, so duplicates, reordering and stale samples are refused.
class TargetValidator {
 public:
  TargetValidator(std::string robot_id, std::uint32_t wire_version,
                  const config::WorkspaceLimitsConfig& workspace, double max_target_age_ms);

  // Judges `sample`; an accepted one becomes the reference for the next. A sample from a
  // session not seen before (a restarted station) starts a new sequence history.
  TargetVerdict Check(const TargetSample& sample);

  // True when `position_m` lies inside the workspace limits.
  bool InsideWorkspace(const Eigen::Vector3d& position_m) const;

 private:
  void Remember(const TargetSample& sample);

  std::string robot_id_;
  std::uint32_t wire_version_;
  config::WorkspaceLimitsConfig workspace_;
  std::int64_t max_age_us_;
  void StartSession(std::uint64_t session_id);

  dds::SessionHistory sessions_;
  bool has_last_ = false;
  std::uint64_t last_sequence_ = 0;
  std::int64_t newest_time_us_ = 0;
};

}  // namespace handpick::robot
