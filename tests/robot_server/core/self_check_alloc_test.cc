// The active self-check runs in the control loop: a whole check (the steps, the person's answer,
// the per-joint events and the status) must not allocate once it has started.
#include <gtest/gtest.h>

#include "robot_server/core/robot_controller.h"
#include "shared/config/config_loader.h"
#include "tests/support/allocation_counter.h"

namespace handpick::robot {
namespace {

TEST(SelfCheckAllocationTest, AWholeCheckDoesNotAllocatePerCycle) {
  const config::RobotConfig config = config::LoadRobotConfig(std::nullopt);
  const hardware::GravityLoadModel gravity(config.servo_bus(), hardware::GeometryOf(config.arm()));
  RobotController controller(config, 1);
  std::int64_t now_us = 1'000'000;
  controller.Start(JointVector(0, 1.2, -1.0, 0.2), now_us);
  TargetSample heartbeat;  // the operator's stream without a hand keeps the link up
  heartbeat.robot_id = config.robot_id();
  heartbeat.wire_version = 1;
  heartbeat.session_id = 5;
  heartbeat.hand_present = false;
  ControlOutput output;
  hardware::JointFeedbacks feedback{};
  const auto cycle = [&] {
    now_us += 10'000;
    ++heartbeat.sequence;
    heartbeat.source_time_us = now_us;
    heartbeat.capture_mono_us = heartbeat.send_mono_us = now_us;
    controller.OnTarget(heartbeat, now_us);
    const auto loads = gravity.Loads(
        {output.setpoint[0], output.setpoint[1], output.setpoint[2], output.setpoint[3]});
    for (int j = 0; j < 4; ++j) {
      feedback[j].position_rad = output.setpoint[j];
      feedback[j].load = loads[j];
      feedback[j].temperature_c = 35;
      feedback[j].voltage_v = 12;
    }
    controller.OnFeedback(feedback, now_us);
    output = controller.Tick(now_us, 0.01);
    ControllerEvent event;
    while (controller.PopEvent(&event)) {
    }
  };
  for (int i = 0; i < 100; ++i) cycle();
  ASSERT_TRUE(controller.OnCommand(CommandKind::kSelfCheck, 0, now_us).applied);
  const SelfCheck& check = controller.status().self_check;
  const std::size_t before = handpick::testing::AllocationsOnThisThread();
  int cycles = 0;
  for (; cycles < 3000 && check.joint_motion == CheckResult::kRunning; ++cycles) {
    cycle();
    if (check.joints[0].verdict == JointCheckVerdict::kAwaitingAnswer) {
      controller.OnCommand(CommandKind::kConfirmYes, 0, now_us);
    }
  }
  const std::size_t allocations = handpick::testing::AllocationsOnThisThread() - before;
  EXPECT_EQ(check.joint_motion, CheckResult::kPass) << "after " << cycles << " cycles";
  EXPECT_GT(cycles, 500) << "the check did not run";
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace handpick::robot
