// Test helper for the monitor's integration test: publishes a robot's RobotStatus (once, so
// only transient-local delivers it to a late monitor), a Fault of another robot id (history
// for late joiners, never repeated), then JointState at
// 50 Hz, TargetPose at 25 Hz and a pick plus a fault every 0.5 s, all with known values, with
// the project's real Writer<T>. Prints "ready" when the writers exist; exits when stdin closes
// or after --seconds.
#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <thread>

#include "shared/dds/dds_flags.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/operator_station/monitor/monitor_test_values.h"

namespace handpick::monitor::testing {
namespace {

using namespace std::chrono_literals;

handpick_RobotStatus PublishedStatus(const std::string& robot_id) {
  auto s = dds::MakeSample<handpick_RobotStatus>(robot_id);
  s.seq = 1;
  s.time_us = dds::WallClockMicros();
  s.mode = handpick_MODE_PICKING_READY;
  s.harvest_phase = handpick_PHASE_GRIP;
  s.last_fault = handpick_FAULT_BAD_TARGET;
  s.fruit_count = kFruitCount;
  s.picks_aborted = 1;
  s.targets_rejected = 3;
  s.last_pick_duration_us = kLastPickDurationUs;
  s.operator_link = handpick_LINK_OK;
  s.tracking_on = true;
  s.speed_fraction = 0.5;
  s.harvest_gesture = handpick_GESTURE_PINCH;
  dds::SetText(s.self_check[0].name, "communication");
  s.self_check[0].result = handpick_CHECK_PASSED;
  dds::SetText(s.self_check[1].name, "joint_2");
  s.self_check[1].result = handpick_CHECK_FAILED;
  dds::SetText(s.self_check[1].detail, "no reply");
  s.self_check_count = 2;
  return s;
}

// Cycle `cycle` of the 50 Hz loop; a new target every second cycle (see monitor_test_values.h).
handpick_JointState JointStateOf(const std::string& robot_id, std::uint64_t cycle,
                                 std::int64_t now_us, std::int64_t& first_write_us) {
  auto s = dds::MakeSample<handpick_JointState>(robot_id);
  s.seq = cycle + 1;
  s.time_us = now_us;
  for (int i = 0; i < 4; ++i) {
    s.joints[i].position_rad = JointPosition(i);
    s.joints[i].temperature_c = JointTemperatureC(i);
    s.joints[i].load_fraction = JointLoadFraction(i);
  }
  s.tools[1].goal_rad = kGripperGoalRad;
  s.cutter_on = true;
  s.applied_target_seq = TargetSeqOfCycle(cycle);
  if (cycle % 2 == 0) first_write_us = now_us;  // the target's goals are written first now
  s.applied_target_capture_time_us = first_write_us - LatencyUsOfTarget(s.applied_target_seq);
  s.goal_write_time_us = now_us;
  s.applied_target_latency_us = now_us - s.applied_target_capture_time_us;
  return s;
}

template <class AnyWriter, class T>
void Write(AnyWriter& writer, const T& sample) {
  if (const dds::Status status = writer.Write(sample); !status) {
    std::cerr << "monitor_test_publisher: " << status.ToString() << "\n";
  }
}

struct Writers {
  explicit Writers(const dds::Participant& p)
      : status(p), faults(p), harvests(p), joints(p), targets(p) {}
  dds::Writer<handpick_RobotStatus> status;
  dds::Writer<handpick_Fault> faults;
  dds::Writer<handpick_HarvestEvent> harvests;
  // Watched as the robot's and the station's are: monitors read the watchers' copy.
  dds::WatchedWriter<handpick_JointState> joints;
  dds::WatchedWriter<handpick_TargetPose> targets;
};

handpick_Fault FaultOf(const std::string& robot_id, handpick_FaultCode code, std::uint64_t seq) {
  auto f = dds::MakeSample<handpick_Fault>(robot_id);
  f.seq = seq;
  f.code = code;
  f.severity = handpick_SEVERITY_ERROR;
  f.active = true;
  f.joint_index = -1;
  f.time_us = dds::WallClockMicros();
  dds::SetText(f.text, "published by monitor_test_publisher");
  return f;
}

// Pick n: started, then completed (kPickDurationUs) or, every third pick, aborted.
void PublishPick(Writers& w, const std::string& robot_id, std::uint32_t pick_number) {
  auto event = dds::MakeSample<handpick_HarvestEvent>(robot_id);
  event.pick_number = pick_number;
  event.phase = handpick_PHASE_IDLE;
  event.time_us = dds::WallClockMicros();
  event.outcome = handpick_OUTCOME_STARTED;
  Write(w.harvests, event);
  const bool aborted = pick_number % 3 == 0;
  event.outcome = aborted ? handpick_OUTCOME_ABORTED : handpick_OUTCOME_COMPLETED;
  event.duration_us = aborted ? kPickDurationUs / 3 : kPickDurationUs;
  if (aborted) dds::SetText(event.reason, "fruit lost");
  Write(w.harvests, event);
}

bool StdinClosed() {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return false;
  char byte = 0;
  return read(STDIN_FILENO, &byte, 1) <= 0;
}

void RunCycle(Writers& w, const std::string& robot_id, std::uint64_t cycle,
              std::int64_t& first_write_us) {
  const std::int64_t now_us = dds::WallClockMicros();
  Write(w.joints, JointStateOf(robot_id, cycle, now_us, first_write_us));
  if (cycle % 2 == 0) {
    auto target = dds::MakeSample<handpick_TargetPose>(robot_id);
    target.seq = cycle / 2 + 1;
    target.capture_time_us = now_us;
    target.send_time_us = now_us;
    target.hand_present = true;
    Write(w.targets, target);
  }
  if (cycle % kCyclesPerPick == kCyclesPerPick - 1) {
    const auto pick = static_cast<std::uint32_t>(cycle / kCyclesPerPick + 1);
    PublishPick(w, robot_id, pick);
    Write(w.faults, FaultOf(robot_id, handpick_FAULT_BAD_TARGET, pick + 1));
  }
}

int Publish(const dds::DdsFlags& flags, double seconds) {
  const dds::Participant participant = dds::MakeParticipant(flags);
  Writers w(participant);
  Write(w.status, PublishedStatus(flags.robot_id));
  Write(w.faults, FaultOf(kHistoryRobotId, handpick_FAULT_SERVO_OVERLOAD, 1));  // history only
  std::cout << "ready" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(seconds));
  std::int64_t first_write_us = 0;
  for (std::uint64_t cycle = 0; std::chrono::steady_clock::now() < end && !StdinClosed(); ++cycle) {
    RunCycle(w, flags.robot_id, cycle, first_write_us);
    std::this_thread::sleep_until(start + kCyclePeriod * static_cast<int>(cycle + 1));
  }
  return 0;
}

}  // namespace
}  // namespace handpick::monitor::testing

int main(int argc, char** argv) {
  CLI::App app{"Publishes known robot samples for the handpick-monitor integration test"};
  handpick::dds::DdsFlags flags;
  double seconds = 120;
  handpick::dds::AddDdsFlags(app, flags);
  app.add_option("--seconds", seconds, "Exit after this long even if stdin stays open");
  CLI11_PARSE(app, argc, argv);
  try {
    return handpick::monitor::testing::Publish(flags, seconds);
  } catch (const std::exception& e) {
    std::cerr << "monitor_test_publisher: " << e.what() << "\n";
    return 1;
  }
}
