#include "robot_server/hardware/tool_drivers/tool_drivers_config_validation.h"

namespace handpick::hardware {
namespace {

constexpr char kWhere[] = "<robot config>";

struct IssueSink {
  std::vector<config::ConfigIssue>* issues;
  void Add(const std::string& field, const std::string& reason) const {
    issues->push_back({kWhere, 0, 0, "tools." + field, reason});
  }
};

std::string Number(double value) {
  std::string text = std::to_string(value);
  text.erase(text.find_last_not_of('0') + 1);
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

void CheckServo(const config::PwmServoConfig& servo, const std::string& name,
                const IssueSink& sink) {
  if (servo.max_pulse_us() == servo.min_pulse_us()) {
    sink.Add(name + ".max_pulse_us", "equals min_pulse_us (" + Number(servo.min_pulse_us()) +
                                         " us): the servo could not move; LDX-335MG uses 500–2500");
  }
  if (servo.max_pulse_us() > servo.period_us()) {
    sink.Add(name + ".max_pulse_us", Number(servo.max_pulse_us()) +
                                         " us is longer than period_us (" +
                                         Number(servo.period_us()) + " us)");
  }
  if (servo.max_deg() > servo.range_deg()) {
    sink.Add(name + ".max_deg", Number(servo.max_deg()) + " deg is beyond range_deg (" +
                                    Number(servo.range_deg()) + " deg)");
  }
  if (servo.initial_deg() < servo.min_deg() || servo.initial_deg() > servo.max_deg()) {
    sink.Add(name + ".initial_deg", Number(servo.initial_deg()) + " deg is outside min_deg … " +
                                        "max_deg (" + Number(servo.min_deg()) + " … " +
                                        Number(servo.max_deg()) + ")");
  }
}

void CheckLinux(const config::ToolDriversConfig& tools, const IssueSink& sink) {
  if (tools.gripper().pwm_chip() == tools.wrist_twist().pwm_chip() &&
      tools.gripper().pwm_channel() == tools.wrist_twist().pwm_channel()) {
    sink.Add("wrist_twist.pwm_channel", "is the gripper's channel too (pwmchip" +
                                            std::to_string(tools.gripper().pwm_chip()) + "/pwm" +
                                            std::to_string(tools.gripper().pwm_channel()) +
                                            "); give each servo its own channel");
  }
  if (tools.cutter_gpio_chip().empty()) {
    sink.Add("cutter_gpio_chip", "is empty; name the GPIO character device, e.g. /dev/gpiochip0");
  }
  if (tools.sysfs_root().empty()) sink.Add("sysfs_root", "is empty; use /sys");
}

}  // namespace

std::vector<config::ConfigIssue> ValidateToolDriversConfig(const config::ToolDriversConfig& tools) {
  std::vector<config::ConfigIssue> issues = config::Validate(tools, kWhere, nullptr);
  for (auto& issue : issues) issue.field = "tools." + issue.field;
  const IssueSink sink{&issues};
  if (tools.backend() != "sim" && tools.backend() != "linux") {
    sink.Add("backend", "unknown tool drivers backend \"" + tools.backend() +
                            "\"; accepted values: \"sim\", \"linux\"");
  }
  CheckServo(tools.gripper(), "gripper", sink);
  CheckServo(tools.wrist_twist(), "wrist_twist", sink);
  if (tools.backend() == "linux") CheckLinux(tools, sink);
  return issues;
}

std::string DescribeIssues(std::string_view what, const std::vector<config::ConfigIssue>& issues) {
  std::string text(what);
  for (const auto& issue : issues) text += "\n  " + issue.field + ": " + issue.reason;
  return text;
}

}  // namespace handpick::hardware
