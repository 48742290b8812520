#include "robot_server/hardware/tool_drivers/tool_drivers.h"

#include <stdexcept>

#include "robot_server/hardware/tool_drivers/tool_drivers_config_validation.h"

namespace handpick::hardware {
namespace {

const config::ToolDriversConfig& RequireUsable(const config::ToolDriversConfig& config) {
  const auto issues = ValidateToolDriversConfig(config);
  if (!issues.empty())
    throw std::invalid_argument(DescribeIssues("cannot build the tool drivers:", issues));
  return config;
}

constexpr char kNotOpen[] = "tool drivers are not open: call Open() first";

constexpr std::size_t Slot(ToolServo servo) { return static_cast<std::size_t>(servo); }

}  // namespace

ToolDrivers::ToolDrivers(const config::ToolDriversConfig& config,
                         std::unique_ptr<ToolOutputsInterface> outputs, std::string_view name)
    : outputs_(std::move(outputs)),
      name_(name),
      gripper_(RequireUsable(config).gripper()),
      wrist_twist_(config.wrist_twist()),
      cutter_max_on_(std::chrono::duration_cast<ToolClock::duration>(
          std::chrono::duration<double>(config.cutter_max_on_s()))),
      initial_gripper_deg_(config.gripper().initial_deg()),
      initial_wrist_twist_deg_(config.wrist_twist().initial_deg()) {}

ToolDrivers::~ToolDrivers() { Close(); }

ToolStatus ToolDrivers::OutputFailed() {
  error_from_outputs_ = true;
  return ToolStatus::kIoError;
}

ToolStatus ToolDrivers::DriverFailed(ToolStatus status, std::string_view text) {
  error_from_outputs_ = false;
  driver_error_ = text;
  return status;
}

void ToolDrivers::Succeeded() {
  error_from_outputs_ = false;
  driver_error_ = {};
}

std::string_view ToolDrivers::last_error() const {
  return error_from_outputs_ ? outputs_->last_error() : driver_error_;
}

ToolStatus ToolDrivers::Open(ToolClock::time_point now) {
  if (open_) return DriverFailed(ToolStatus::kWrongState, "tool drivers are already open");
  command_deg_[Slot(ToolServo::kGripper)] = initial_gripper_deg_;
  command_deg_[Slot(ToolServo::kWristTwist)] = initial_wrist_twist_deg_;
  pulse_us_[Slot(ToolServo::kGripper)] = *gripper_.PulseForAngle(initial_gripper_deg_);
  pulse_us_[Slot(ToolServo::kWristTwist)] = *wrist_twist_.PulseForAngle(initial_wrist_twist_deg_);
  if (!outputs_->Open(pulse_us_[0], pulse_us_[1])) return OutputFailed();
  if (!outputs_->WriteCutter(false)) {
    outputs_->Close();
    return OutputFailed();
  }
  outputs_->Update(now);
  open_ = true;
  cutter_on_ = false;
  cutter_time_limited_ = false;
  Succeeded();
  return ToolStatus::kOk;
}

ToolStatus ToolDrivers::SetServoAngle(ToolServo servo, double deg) {
  if (!open_) return DriverFailed(ToolStatus::kWrongState, kNotOpen);
  const PwmServoMapping& mapping = servo == ToolServo::kGripper ? gripper_ : wrist_twist_;
  const auto pulse_us = mapping.PulseForAngle(deg);
  if (!pulse_us) {
    return DriverFailed(ToolStatus::kInvalidArgument,
                        servo == ToolServo::kGripper
                            ? "gripper angle is NaN or outside tools.gripper.[min_deg, max_deg]"
                            : "wrist twist angle is NaN or outside "
                              "tools.wrist_twist.[min_deg, max_deg]");
  }
  if (!outputs_->WritePulse(servo, *pulse_us)) return OutputFailed();
  command_deg_[Slot(servo)] = deg;
  pulse_us_[Slot(servo)] = *pulse_us;
  Succeeded();
  return ToolStatus::kOk;
}

ToolStatus ToolDrivers::SetGripperAngle(double deg) {
  return SetServoAngle(ToolServo::kGripper, deg);
}

ToolStatus ToolDrivers::SetWristTwistAngle(double deg) {
  return SetServoAngle(ToolServo::kWristTwist, deg);
}

ToolStatus ToolDrivers::SwitchCutterOff() {
  if (!outputs_->WriteCutter(false)) {
    // Still (possibly) running: make the next Update retry at once.
    cutter_deadline_ = ToolClock::time_point::min();
    return OutputFailed();
  }
  cutter_on_ = false;
  return ToolStatus::kOk;
}

ToolStatus ToolDrivers::SetCutter(bool on, ToolClock::time_point now) {
  if (!open_) return DriverFailed(ToolStatus::kWrongState, kNotOpen);
  if (!on) {
    cutter_time_limited_ = false;
    return SwitchCutterOff();
  }
  if (cutter_time_limited_) {
    return DriverFailed(ToolStatus::kCutterTimeLimit,
                        "cutter reached tools.cutter_max_on_s; switch it off before running it "
                        "again");
  }
  if (cutter_on_) return ToolStatus::kOk;  // keeps the first deadline
  if (!outputs_->WriteCutter(true)) return OutputFailed();
  cutter_on_ = true;
  cutter_deadline_ = now + cutter_max_on_;
  Succeeded();
  return ToolStatus::kOk;
}

ToolStatus ToolDrivers::Update(ToolClock::time_point now) {
  if (!open_) return ToolStatus::kOk;
  outputs_->Update(now);
  if (!cutter_on_ || now < cutter_deadline_) return ToolStatus::kOk;
  const ToolStatus off = SwitchCutterOff();
  if (off != ToolStatus::kOk) return off;
  cutter_time_limited_ = true;
  return DriverFailed(ToolStatus::kCutterTimeLimit,
                      "cutter switched off: it ran for tools.cutter_max_on_s");
}

void ToolDrivers::Close() {
  if (!open_) return;
  outputs_->Close();
  open_ = false;
  cutter_on_ = false;
}

ToolsState ToolDrivers::state() const {
  ToolsState state;
  state.open = open_;
  state.gripper_command_deg = command_deg_[Slot(ToolServo::kGripper)];
  state.wrist_twist_command_deg = command_deg_[Slot(ToolServo::kWristTwist)];
  state.gripper_pulse_us = pulse_us_[Slot(ToolServo::kGripper)];
  state.wrist_twist_pulse_us = pulse_us_[Slot(ToolServo::kWristTwist)];
  state.cutter_on = cutter_on_;
  state.cutter_time_limited = cutter_time_limited_;
  state.cutter_deadline = cutter_deadline_;
  if (const auto simulated = outputs_->Simulated()) {
    state.has_simulation = true;
    state.simulated = *simulated;
  }
  return state;
}

}  // namespace handpick::hardware
