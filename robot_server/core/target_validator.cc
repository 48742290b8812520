#include "robot_server/core/target_validator.h"

#include <algorithm>
#include <cmath>

#include "shared/kinematics/joint_vector.h"

namespace handpick::robot {

std::string_view TargetVerdictName(TargetVerdict verdict) {
  switch (verdict) {
    case TargetVerdict::kAccept: return "accepted";
    case TargetVerdict::kNoHand: return "no hand";
    case TargetVerdict::kWrongRobot: return "addressed to another robot";
    case TargetVerdict::kWireVersion: return "incompatible wire version";
    case TargetVerdict::kNotFinite: return "non-finite value";
    case TargetVerdict::kOldSession: return "from a replaced station session";
    case TargetVerdict::kDuplicate: return "duplicate sequence number";
    case TargetVerdict::kOutOfOrder: return "sequence number older than the last accepted";
    case TargetVerdict::kStale: return "stale source timestamp";
    case TargetVerdict::kLate: return "older than max_target_age";
    case TargetVerdict::kOutsideWorkspace: return "outside the workspace";
    case TargetVerdict::kImplausible: return "implausible time, session, sequence or angle";
  }
  return "unknown";
}

namespace {
// 2100-01-01 in µs since the Unix epoch: no real clock or counter of a station reaches it.
constexpr std::int64_t kLatestUs = 4'102'444'800'000'000;
bool InRange(std::int64_t value) { return value >= 0 && value <= kLatestUs; }
bool InRange(std::uint64_t value) { return value <= static_cast<std::uint64_t>(kLatestUs); }
}  // namespace

bool IsPlausibleStamp(std::uint64_t session_id, std::uint64_t sequence, std::int64_t time_us) {
  // Session 0 is no station's (ids are drawn from 1): it could never be replaced.
  return session_id != 0 && InRange(session_id) && InRange(sequence) && InRange(time_us);
}

bool IsPlausible(const TargetSample& s) {
  return IsPlausibleStamp(s.session_id, s.sequence, s.source_time_us) &&
         InRange(s.capture_time_us) && InRange(s.send_time_us) && InRange(s.hand_frame_id) &&
         // A station stamps every target (wire version 3): without a stamp its age is unknown.
         s.capture_mono_us > 0 && s.send_mono_us > 0 && InRange(s.capture_mono_us) &&
         InRange(s.send_mono_us) && InRange(s.echo_robot_mono_us) &&
         InRange(s.echo_receive_mono_us) && s.age_us >= -1 && s.age_us <= kLatestUs;
}

bool AnglesInRange(const TargetSample& s) {
  return std::abs(s.approach_pitch_rad) <= M_PI && std::abs(s.wrist_twist_rad) <= M_PI;
}

bool IsFaultVerdict(TargetVerdict verdict) {
  return verdict != TargetVerdict::kAccept && verdict != TargetVerdict::kNoHand &&
         verdict != TargetVerdict::kWrongRobot;
}

TargetValidator::TargetValidator(std::string robot_id, std::uint32_t wire_version,
                                 const config::WorkspaceLimitsConfig& workspace,
                                 double max_target_age_ms)
    : robot_id_(std::move(robot_id)),
      wire_version_(wire_version),
      workspace_(workspace),
      max_age_us_(static_cast<std::int64_t>(max_target_age_ms * 1000.0)) {}

bool TargetValidator::InsideWorkspace(const Eigen::Vector3d& p) const {
  const double tol = workspace_.tolerance_m();
  const double radius = std::hypot(p.x(), p.y());
  const double waist_deg = kinematics::RadToDeg(std::atan2(p.y(), p.x()));
  const double waist_tol_deg = radius > 0 ? kinematics::RadToDeg(tol / radius) : 0;
  return radius >= workspace_.min_radius_m() - tol && radius <= workspace_.max_radius_m() + tol &&
         p.z() >= workspace_.min_height_m() - tol && p.z() <= workspace_.max_height_m() + tol &&
         waist_deg >= workspace_.min_waist_deg() - waist_tol_deg &&
         waist_deg <= workspace_.max_waist_deg() + waist_tol_deg;
}

TargetVerdict TargetValidator::Check(const TargetSample& s) {
  if (s.robot_id != robot_id_) return TargetVerdict::kWrongRobot;
  if (s.wire_version != wire_version_) return TargetVerdict::kWireVersion;
  // Before the session and sequence checks: an implausible value must not become history.
  if (!IsPlausible(s)) return TargetVerdict::kImplausible;
  switch (sessions_.Classify(s.session_id)) {
    case dds::SessionHistory::Kind::kReplaced: return TargetVerdict::kOldSession;
    case dds::SessionHistory::Kind::kNew: StartSession(s.session_id); break;
    case dds::SessionHistory::Kind::kCurrent: break;
  }
  if (has_last_ && s.sequence == last_sequence_) return TargetVerdict::kDuplicate;
  if (has_last_ && s.sequence < last_sequence_) return TargetVerdict::kOutOfOrder;
  if (has_last_ && s.source_time_us < newest_time_us_ - max_age_us_) return TargetVerdict::kStale;
  // Also a hand-less sample: a late one must not count as hearing from the station.
  if (s.age_us > max_age_us_) return TargetVerdict::kLate;
  if (!s.hand_present) {
    // The sequence still advances so a hand-less sample cannot be replayed later.
    Remember(s);
    return TargetVerdict::kNoHand;
  }
  if (!s.position_m.allFinite() || !std::isfinite(s.approach_pitch_rad) ||
      !std::isfinite(s.wrist_twist_rad)) {
    return TargetVerdict::kNotFinite;
  }
  if (!AnglesInRange(s)) return TargetVerdict::kImplausible;
  if (!InsideWorkspace(s.position_m)) return TargetVerdict::kOutsideWorkspace;
  Remember(s);
  return TargetVerdict::kAccept;
}

void TargetValidator::Remember(const TargetSample& s) {
  has_last_ = true;
  last_sequence_ = s.sequence;
  newest_time_us_ = std::max(newest_time_us_, s.source_time_us);
}

void TargetValidator::StartSession(std::uint64_t session_id) {
  sessions_.Start(session_id);
  has_last_ = false;
  last_sequence_ = 0;
  newest_time_us_ = 0;
}

}  // namespace handpick::robot
