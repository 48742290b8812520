#include "operator_station/console/console_state.h"

#include <cmath>

#include "operator_station/console/hand_reading.h"
#include "shared/dds/text_field.h"
#include "shared/wire/sample_json.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::console {
namespace {

using nlohmann::json;

constexpr std::int64_t kPlotWindowUs = 60'000'000;  // the plots show the last minute
constexpr std::int64_t kPlotPeriodUs = 100'000;     // at 10 points a second
constexpr std::size_t kPlotPointsPerSnapshot = 20;  // a page that missed a few snapshots catches up
constexpr std::int64_t kRefusedShownUs = 30'000'000;  // a dropped robot sample stays listed

double AgeMs(std::int64_t now_us, std::int64_t then_us) {
  return then_us == 0 ? -1.0 : static_cast<double>(now_us - then_us) / 1000.0;
}

std::string Name(std::string_view enum_name) { return std::string(wire::WithoutPrefix(enum_name)); }

json Vector(const handpick_Vec3& v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

ConsoleState::ConsoleState() : history_(kPlotWindowUs, kPlotPeriodUs) {}

void ConsoleState::OnHandFrame(const handpick_HandFrameSample& sample, std::int64_t now_us) {
  hand_ = sample;
  hand_received_us_ = now_us;
}

void ConsoleState::OnTarget(const handpick_TargetPose& sample, std::int64_t now_us) {
  target_ = sample;
  target_received_us_ = now_us;
}

void ConsoleState::OnGesture(const handpick_GestureEvent& sample) {
  gesture_ = sample;
  AddEvent(sample.time_us, "gesture",
           "gesture " + Name(wire::GestureKindName(sample.kind)) + " from " +
               std::string(dds::TextOf(sample.station_id)));
}

void ConsoleState::OnCommand(const handpick_OperatorCommand& sample) {
  commands_.push_back(sample);
  if (commands_.size() > kLogEntries) commands_.pop_front();
}

void ConsoleState::OnJointState(const handpick_JointState& sample, std::int64_t now_us) {
  session_.Add(sample);
  joints_ = sample;
  joints_received_us_ = now_us;
  if (history_.Add(sample)) newest_plot_us_ = sample.time_us;
  // One latency sample per target that reached the bus (as the station's own summary counts).
  // The robot measures it across the two machines' clocks (-1: not yet measurable).
  if (sample.applied_target_seq != 0 && sample.applied_target_seq != last_latency_seq_ &&
      sample.applied_target_latency_us >= 0) {
    last_latency_seq_ = sample.applied_target_seq;
    last_latency_ms_ = static_cast<double>(sample.applied_target_latency_us) / 1000.0;
    last_latency_uncertainty_ms_ = static_cast<double>(sample.latency_uncertainty_us) / 1000.0;
    recent_latency_ms_.Add(last_latency_ms_);
  }
}

void ConsoleState::OnRobotStatus(const handpick_RobotStatus& sample, std::int64_t now_us) {
  session_.Add(sample);
  NoteStatusChanges(sample);
  if (sample.tracking_on && tracking_since_us_ == 0) tracking_since_us_ = sample.time_us;
  status_ = sample;
  status_received_us_ = now_us;
}

void ConsoleState::NoteStatusChanges(const handpick_RobotStatus& next) {
  const bool first = !status_.has_value();
  if (first || status_->mode != next.mode) {
    AddEvent(next.time_us, "mode", "mode " + Name(wire::RobotModeName(next.mode)));
  }
  if (!first && status_->tracking_on != next.tracking_on) {
    AddEvent(next.time_us, "tracking", next.tracking_on ? "tracking on" : "tracking off");
  }
  if (!first && status_->speed_fraction != next.speed_fraction) {
    AddEvent(next.time_us, "setting", "speed " + std::to_string(next.speed_fraction).substr(0, 4));
  }
  if (!first && status_->harvest_gesture != next.harvest_gesture) {
    AddEvent(next.time_us, "setting",
             "harvest gesture " + Name(wire::GestureKindName(next.harvest_gesture)));
  }
}

void ConsoleState::OnHarvestEvent(const handpick_HarvestEvent& sample) {
  session_.Add(sample);
  const std::string outcome = Name(wire::HarvestOutcomeName(sample.outcome));
  std::string text = "pick " + std::to_string(sample.pick_number) + " " +
                     Name(wire::HarvestPhaseName(sample.phase)) + " " + outcome;
  if (sample.reason[0] != '\0') text += ": " + std::string(dds::TextOf(sample.reason));
  AddEvent(sample.time_us, "harvest", std::move(text));
  if (sample.phase == handpick_PHASE_IDLE && sample.outcome == handpick_OUTCOME_COMPLETED) {
    ++picks_completed_;
    pick_s_total_ += static_cast<double>(sample.duration_us) / 1e6;
    last_completed_us_ = sample.time_us;
  }
}

void ConsoleState::OnFault(const handpick_Fault& sample) {
  session_.Add(sample);
  const auto key =
      std::make_pair(static_cast<int>(sample.code), static_cast<int>(sample.joint_index));
  if (sample.active) {
    active_faults_[key] = sample;
  } else {
    active_faults_.erase(key);
  }
  AddEvent(sample.time_us, "fault",
           std::string(sample.active ? "" : "cleared ") + Name(wire::FaultCodeName(sample.code)) +
               ": " + std::string(dds::TextOf(sample.text)));
}

void ConsoleState::AddEvent(std::int64_t time_us, std::string kind, std::string text) {
  events_.push_back({{"t", static_cast<double>(time_us) / 1000.0},
                     {"kind", std::move(kind)},
                     {"text", std::move(text)}});
  if (events_.size() > kLogEntries) events_.pop_front();
}

json ConsoleState::HandJson(std::int64_t now_us) const {
  json hand = {{"present", hand_ && hand_->hand_present},
               {"age_ms", AgeMs(now_us, hand_received_us_)}};
  if (hand_ && hand_->hand_present) {
    json tips = json::array();
    for (const handpick_Vec3& tip : hand_->fingertips_mm) tips.push_back(Vector(tip));
    hand["palm_mm"] = Vector(hand_->palm_position_mm);
    hand["normal"] = Vector(hand_->palm_normal);
    hand["fingertips_mm"] = std::move(tips);
    hand["side"] = EstimateHandSide(*hand_);
    hand["fingers_extended"] = CountExtendedFingers(*hand_);
    hand["grab"] = hand_->grab_strength;
    hand["pinch"] = hand_->pinch_strength;
  }
  if (gesture_) {
    hand["gesture"] = Name(wire::GestureKindName(gesture_->kind));
    hand["gesture_age_ms"] = AgeMs(now_us, gesture_->time_us);
  }
  if (target_) {
    hand["target"] = {{"present", target_->hand_present},
                      {"position_m", Vector(target_->position_m)},
                      {"clamped", target_->clamped},
                      {"seq", target_->seq},
                      {"age_ms", AgeMs(now_us, target_received_us_)}};
  }
  return hand;
}

json ConsoleState::RobotJson(std::int64_t now_us) const {
  json robot = {{"seen", status_.has_value()},
                {"status_age_ms", AgeMs(now_us, status_received_us_)},
                {"joints_age_ms", AgeMs(now_us, joints_received_us_)}};
  if (!status_) return robot;
  const handpick_RobotStatus& s = *status_;
  json checks = json::array();
  for (std::uint32_t i = 0; i < s.self_check_count && i < handpick_SELF_CHECK_ITEMS_MAX; ++i) {
    checks.push_back({{"name", std::string(dds::TextOf(s.self_check[i].name))},
                      {"result", Name(wire::SelfCheckResultName(s.self_check[i].result))},
                      {"detail", std::string(dds::TextOf(s.self_check[i].detail))}});
  }
  robot.update({{"mode", Name(wire::RobotModeName(s.mode))},
                {"phase", Name(wire::HarvestPhaseName(s.harvest_phase))},
                {"link", Name(wire::LinkStateName(s.operator_link))},
                {"tracking_on", s.tracking_on},
                {"estop_latched", s.estop_latched},
                {"fault_latched", s.fault_latched},
                {"rearm_required", s.rearm_required},
                {"arm_moving", s.arm_moving},
                {"speed", s.speed_fraction},
                {"harvest_gesture", Name(wire::GestureKindName(s.harvest_gesture))},
                {"last_fault", Name(wire::FaultCodeName(s.last_fault))},
                {"targets_rejected", s.targets_rejected},
                {"last_command_seq", s.last_command_seq},
                {"last_command_session_id", s.last_command_session_id},
                {"self_check", std::move(checks)}});
  return robot;
}

json ConsoleState::JointsJson() const {
  json joints = {{"arm", json::array()}, {"tools", json::array()}};
  if (!joints_) return joints;
  for (const handpick_ServoState& servo : joints_->joints)
    joints["arm"].push_back(wire::ToJson(servo));
  for (const handpick_ServoState& servo : joints_->tools)
    joints["tools"].push_back(wire::ToJson(servo));
  joints["cutter_on"] = joints_->cutter_on;
  return joints;
}

json ConsoleState::HarvestJson() const {
  const std::uint32_t fruit_count = status_ ? status_->fruit_count : picks_completed_;
  const double per_fruit_s =
      picks_completed_ > 0 && tracking_since_us_ > 0 && last_completed_us_ > tracking_since_us_
          ? static_cast<double>(last_completed_us_ - tracking_since_us_) / 1e6 / picks_completed_
          : 0.0;
  return {
      {"fruit_count", fruit_count},
      {"picks_aborted", status_ ? status_->picks_aborted : 0u},
      {"picks_seen", picks_completed_},
      {"mean_pick_s", picks_completed_ > 0 ? pick_s_total_ / picks_completed_ : 0.0},
      {"time_per_fruit_s", per_fruit_s},
      {"last_pick_s", status_ ? static_cast<double>(status_->last_pick_duration_us) / 1e6 : 0.0},
      {"session", session_.Json()}};
}

json ConsoleState::CommandsJson() const {
  const std::uint64_t applied = status_ ? status_->last_command_seq : 0;
  json commands = json::array();
  for (const handpick_OperatorCommand& c : commands_) {
    commands.push_back({{"t", static_cast<double>(c.time_us) / 1000.0},
                        {"seq", c.seq},
                        {"command", Name(wire::CommandKindName(c.kind))},
                        {"speed", c.speed_fraction},
                        {"gesture", Name(wire::GestureKindName(c.harvest_gesture))},
                        {"station", std::string(dds::TextOf(c.station_id))},
                        {"applied", applied >= c.seq}});
  }
  return commands;
}

json ConsoleState::Snapshot(std::int64_t now_us, std::int64_t plot_since_us) const {
  const stats::Summary latency = recent_latency_ms_.Summarize();
  json faults = json::array();
  for (const auto& [key, fault] : active_faults_) {
    faults.push_back({{"code", Name(wire::FaultCodeName(fault.code))},
                      {"severity", Name(wire::FaultSeverityName(fault.severity))},
                      {"joint", fault.joint_index},
                      {"text", std::string(dds::TextOf(fault.text))}});
  }
  if (refused_.count() != 0 && now_us - refused_.latest_us() < kRefusedShownUs) {
    faults.push_back(
        {{"code", "INVALID_ROBOT_DATA"},
         {"severity", "ERROR"},
         {"joint", -1},
         {"text", std::to_string(refused_.count()) + " sample(s) from the robot dropped: " +
                      std::string(refused_.latest().text()) +
                      ". Check that robot_server runs the same handpick version "
                      "and look at its log."}});
  }
  json plot = json::array();
  for (const JointPoint& point : history_.Since(plot_since_us, kPlotPointsPerSnapshot)) {
    plot.push_back(ToJson(point));
  }
  return {{"type", "state"},
          {"time_ms", static_cast<double>(now_us) / 1000.0},
          {"hand", HandJson(now_us)},
          {"robot", RobotJson(now_us)},
          {"joints", JointsJson()},
          {"latency_ms",
           {{"last", last_latency_ms_},
            {"uncertainty", last_latency_uncertainty_ms_},
            {"method", "one-way, offset-corrected"},
            {"p50", latency.p50},
            {"p99", latency.p99},
            {"count", latency.count}}},
          {"harvest", HarvestJson()},
          {"faults", std::move(faults)},
          {"camera", camera_.Json(now_us)},
          {"commands", CommandsJson()},
          {"events", json(events_)},
          {"plot", std::move(plot)}};
}

json ConsoleState::PlotHistory() const {
  json points = json::array();
  for (const JointPoint& point : history_.All()) points.push_back(ToJson(point));
  return points;
}

}  // namespace handpick::console
