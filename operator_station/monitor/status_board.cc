#include "operator_station/monitor/status_board.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "shared/dds/text_field.h"
#include "shared/wire/sample_json.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::monitor {
namespace {

constexpr std::string_view kRowFormat =
    "{:<12} {:<15} {:<14} {:<5} {:<9} {:<11} {:>5} {:>9} {:>5} {:<22}";
constexpr std::string_view kServoFormat = "{:<15} {:<15}";

// "estop+fault+rearm", or "-" when nothing is latched.
std::string LatchText(const handpick_RobotStatus& status) {
  std::string text;
  const auto add = [&text](bool on, std::string_view name) {
    if (!on) return;
    if (!text.empty()) text += '+';
    text += name;
  };
  add(status.estop_latched, "estop");
  add(status.fault_latched, "fault");
  add(status.rearm_required, "rearm");
  return text.empty() ? "-" : text;
}

std::string PickDurationText(std::int64_t duration_us) {
  if (duration_us <= 0) return "-";
  return fmt::format("{:.1f}s", static_cast<double>(duration_us) / 1e6);
}

std::string LastFaultText(handpick_FaultCode code) {
  return code == handpick_FAULT_NONE ? "-" : wire::DisplayName(wire::FaultCodeName(code));
}

// "25/26/31/24" from each joint's `value` as text, or "?" for a stale joint.
template <class Value>
std::string PerJoint(const JointServos& joints, Value&& value) {
  std::string text;
  for (const handpick_ServoState& joint : joints) {
    if (!text.empty()) text += '/';
    text += joint.stale ? std::string("?") : value(joint);
  }
  return text;
}

std::string TemperatureText(const JointServos& joints) {
  return PerJoint(joints, [](const handpick_ServoState& joint) {
    return std::to_string(std::lround(joint.temperature_c));
  });
}

double AgeSeconds(std::int64_t age_us) {
  return static_cast<double>(std::max<std::int64_t>(0, age_us)) / 1e6;
}

}  // namespace

std::string StatusHeader() {
  return fmt::format(fmt::runtime(kRowFormat), "ROBOT", "MODE", "PHASE", "TRACK", "LINK", "LATCH",
                     "FRUIT", "LAST_PICK", "SPEED", "LAST_FAULT") +
         " " + fmt::format(fmt::runtime(kServoFormat), "TEMP_C", "LOAD_%") + " AGE";
}

std::string StatusFields(const handpick_RobotStatus& status) {
  return fmt::format(
      fmt::runtime(kRowFormat), dds::TextOf(status.robot_id),
      wire::DisplayName(wire::RobotModeName(status.mode)),
      wire::DisplayName(wire::HarvestPhaseName(status.harvest_phase)),
      status.tracking_on ? "on" : "off",
      wire::DisplayName(wire::LinkStateName(status.operator_link)), LatchText(status),
      status.fruit_count, PickDurationText(status.last_pick_duration_us),
      fmt::format("{:.0f}%", status.speed_fraction * 100.0), LastFaultText(status.last_fault));
}

std::string ServoFields(const std::optional<JointServos>& joints) {
  if (!joints) return fmt::format(fmt::runtime(kServoFormat), "-", "-");
  const std::string loads = PerJoint(*joints, [](const handpick_ServoState& joint) {
    return std::to_string(std::lround(joint.load_fraction * 100.0));  // never "-0"
  });
  return fmt::format(fmt::runtime(kServoFormat), TemperatureText(*joints), loads);
}

std::string StatusLine(const handpick_RobotStatus& status, const std::optional<JointServos>& joints,
                       std::int64_t age_us) {
  return fmt::format("{} {} {:.1f}s", StatusFields(status), ServoFields(joints),
                     AgeSeconds(age_us));
}

nlohmann::json StatusJson(const handpick_RobotStatus& status,
                          const std::optional<JointServos>& joints, std::int64_t age_us) {
  nlohmann::json json = wire::ToJson(status);
  json["age_s"] = AgeSeconds(age_us);
  json["joints"] = nullptr;
  if (joints) {
    json["joints"] = nlohmann::json::array();
    for (std::size_t j = 0; j < joints->size(); ++j) {
      const handpick_ServoState& joint = (*joints)[j];
      json["joints"].push_back({{"name", wire::JointSlotName(j)},
                                {"temperature_c", joint.temperature_c},
                                {"load_fraction", joint.load_fraction},
                                {"stale", joint.stale}});
    }
  }
  return json;
}

bool RobotStatusBoard::Update(const handpick_RobotStatus& status, std::int64_t received_us) {
  const std::string id(dds::TextOf(status.robot_id));
  const auto found = robots_.find(id);
  const bool changed =
      found == robots_.end() || StatusFields(found->second.status) != StatusFields(status);
  robots_.insert_or_assign(id, Entry{status, received_us});
  return changed;
}

bool RobotStatusBoard::UpdateJoints(const handpick_JointState& joint_state) {
  const std::string id(dds::TextOf(joint_state.robot_id));
  JointServos joints;
  std::copy(std::begin(joint_state.joints), std::end(joint_state.joints), joints.begin());
  const auto found = joints_.find(id);
  const bool changed =
      found == joints_.end() || TemperatureText(found->second) != TemperatureText(joints);
  joints_.insert_or_assign(id, joints);
  return changed && Has(id);
}

bool RobotStatusBoard::AllHaveJoints() const {
  return std::all_of(robots_.begin(), robots_.end(),
                     [this](const auto& robot) { return joints_.count(robot.first) > 0; });
}

std::optional<JointServos> RobotStatusBoard::JointsOf(std::string_view robot_id) const {
  const auto found = joints_.find(robot_id);
  if (found == joints_.end()) return std::nullopt;
  return found->second;
}

bool RobotStatusBoard::Has(std::string_view robot_id) const {
  return robots_.find(robot_id) != robots_.end();
}

std::vector<std::string> RobotStatusBoard::RobotIds() const {
  std::vector<std::string> ids;
  for (const auto& [id, status] : robots_) ids.push_back(id);
  return ids;
}

std::string RobotStatusBoard::LineOf(std::string_view robot_id, std::int64_t now_us) const {
  const auto found = robots_.find(robot_id);
  if (found == robots_.end()) return std::string();
  return StatusLine(found->second.status, JointsOf(robot_id), now_us - found->second.received_us);
}

std::string RobotStatusBoard::Render(std::int64_t now_us) const {
  std::string text = StatusHeader() + "\n";
  for (const auto& [id, entry] : robots_) {
    text += StatusLine(entry.status, JointsOf(id), now_us - entry.received_us) + "\n";
  }
  return text;
}

std::string RobotStatusBoard::JsonOf(std::string_view robot_id, std::int64_t now_us) const {
  const auto found = robots_.find(robot_id);
  if (found == robots_.end()) return std::string();
  return wire::ToJsonLine(
      StatusJson(found->second.status, JointsOf(robot_id), now_us - found->second.received_us));
}

std::string RobotStatusBoard::RenderJson(std::int64_t now_us) const {
  std::string text;
  for (const auto& [id, entry] : robots_) text += JsonOf(id, now_us) + "\n";
  return text;
}

}  // namespace handpick::monitor
