#include "robot_server/hardware/dynamixel/servo_channels.h"

#include <map>
#include <string>

#include "robot_server/hardware/joint_servo_config.h"

namespace handpick::hardware::dynamixel {
namespace {

std::string Field(Joint joint, const char* name) {
  return "servo_bus." + std::string(JointName(joint)) + "." + name;
}

void Report(std::vector<config::ConfigIssue>* issues, std::string field, std::string reason) {
  config::ConfigIssue issue;
  issue.file = "<servo_bus>";
  issue.field = std::move(field);
  issue.reason = std::move(reason);
  issues->push_back(std::move(issue));
}

// Joints are checked in order; `ids` maps each id seen to the first joint that uses it.
void CheckJoint(const config::ServoBusConfig& bus, Joint joint, std::map<std::uint32_t, Joint>* ids,
                std::vector<config::ConfigIssue>* issues) {
  const config::JointServoConfig& servo = JointServoConfigOf(bus, joint);
  const ServoModel* model = FindModel(servo.model());
  if (model == nullptr) {
    Report(
        issues, Field(joint, "model"),
        "unknown servo model \"" + servo.model() + "\"; use \"mx28-p1\", \"mx28-p2\" or \"ax12a\"");
    return;
  }
  if (const auto [first, added] = ids->emplace(servo.id(), joint); !added) {
    Report(issues, Field(joint, "id"),
           "id " + std::to_string(servo.id()) + " is also " + Field(first->second, "id") +
               "; give every servo its own id (handpick-dxl set-id)");
  }
  if (servo.direction() != 1 && servo.direction() != -1) {
    Report(issues, Field(joint, "direction"), "must be 1 or -1");
  }
  const std::int32_t last_tick = model->position_ticks - 1;
  const auto in_range = [&](std::int32_t ticks) { return ticks >= 0 && ticks <= last_tick; };
  const std::string range =
      "0 … " + std::to_string(last_tick) + " ticks for " + std::string(model->display);
  if (!in_range(servo.zero_offset_ticks())) {
    Report(issues, Field(joint, "zero_offset_ticks"), "must be within " + range);
  }
  if (servo.has_min_position_ticks() && !in_range(servo.min_position_ticks())) {
    Report(issues, Field(joint, "min_position_ticks"), "must be within " + range);
  }
  if (servo.has_max_position_ticks() && !in_range(servo.max_position_ticks())) {
    Report(issues, Field(joint, "max_position_ticks"), "must be within " + range);
  }
  if (!BpsToBaudCode(model->protocol, bus.baud())) {
    Report(issues, "servo_bus.baud",
           std::to_string(bus.baud()) + " bit/s is not a rate " + std::string(model->display) +
               " can use");
  }
}

}  // namespace

double ServoChannel::TicksToJoint(std::int32_t ticks) const {
  return direction * (ticks - zero_offset_ticks) * model->radians_per_tick();
}

double ServoChannel::JointToTicks(double rad) const {
  return zero_offset_ticks + direction * rad / model->radians_per_tick();
}

std::vector<config::ConfigIssue> CheckServoBusConfig(const config::ServoBusConfig& bus) {
  std::vector<config::ConfigIssue> issues;
  std::map<std::uint32_t, Joint> ids;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    CheckJoint(bus, static_cast<Joint>(i), &ids, &issues);
  }
  return issues;
}

ServoChannels ChannelsFromConfig(const config::ServoBusConfig& bus) {
  std::vector<config::ConfigIssue> issues = CheckServoBusConfig(bus);
  if (!issues.empty()) throw config::ConfigError(std::move(issues));
  ServoChannels channels;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const Joint joint = static_cast<Joint>(i);
    const config::JointServoConfig& servo = JointServoConfigOf(bus, joint);
    ServoChannel& channel = channels[i];
    channel.joint = joint;
    channel.id = static_cast<std::uint8_t>(servo.id());
    channel.model = FindModel(servo.model());
    channel.zero_offset_ticks = servo.zero_offset_ticks();
    channel.direction = servo.direction();
    channel.min_ticks = servo.min_position_ticks();
    channel.max_ticks = servo.has_max_position_ticks() ? servo.max_position_ticks()
                                                       : channel.model->position_ticks - 1;
  }
  return channels;
}

}  // namespace handpick::hardware::dynamixel
