#include "operator_station/monitor/status_board.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "shared/dds/text_field.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::monitor {
namespace {

constexpr std::string_view kRowFormat =
    "{:<12} {:<15} {:<14} {:<5} {:<9} {:<11} {:>5} {:>9} {:>5} {:<22}";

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

}  // namespace

std::string StatusHeader() {
  return fmt::format(fmt::runtime(kRowFormat), "ROBOT", "MODE", "PHASE", "TRACK", "LINK", "LATCH",
                     "FRUIT", "LAST_PICK", "SPEED", "LAST_FAULT") +
         " AGE";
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

std::string StatusLine(const handpick_RobotStatus& status, std::int64_t age_us) {
  return fmt::format("{} {:.1f}s", StatusFields(status),
                     static_cast<double>(std::max<std::int64_t>(0, age_us)) / 1e6);
}

bool RobotStatusBoard::Update(const handpick_RobotStatus& status, std::int64_t received_us) {
  const std::string id(dds::TextOf(status.robot_id));
  const auto found = robots_.find(id);
  const bool changed =
      found == robots_.end() || StatusFields(found->second.status) != StatusFields(status);
  robots_.insert_or_assign(id, Entry{status, received_us});
  return changed;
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
  return StatusLine(found->second.status, now_us - found->second.received_us);
}

std::string RobotStatusBoard::Render(std::int64_t now_us) const {
  std::string text = StatusHeader() + "\n";
  for (const auto& [id, entry] : robots_) {
    text += StatusLine(entry.status, now_us - entry.received_us) + "\n";
  }
  return text;
}

}  // namespace handpick::monitor
