// Network faults between two hosts: operator_station in one network namespace, robot_server in
// another, joined by a veth pair, over the Wi-Fi unicast DDS profile. The robot's side of the
// link is impaired with iptables (random loss, a full cut) and handpick-netem-delay (NFQUEUE).
// The robot is watched by handpick-monitor processes in its own namespace, so what they see
// crossed no impaired link. Timing bounds are generous safety limits for a loaded 2-core CI;
// the measured figures are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <set>
#include <thread>

#include "shared/dds/wall_clock.h"
#include "tests/network/joint_state_json.h"
#include "tests/network/link_impairment.h"
#include "tests/network/monitor_feed.h"
#include "tests/network/namespace_launch.h"
#include "tests/network/namespace_pair.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"
#include "tests/system/motion_checks.h"

namespace handpick::network_testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using system_testing::CheckSteps;
using system_testing::ConfiguredJointSpeeds;
using system_testing::MaxAbsVelocity;
using system_testing::MaxDrift;
using system_testing::StepCheck;

constexpr std::int64_t kSecondUs = 1'000'000;
constexpr std::int64_t kMsUs = 1'000;
// "Stopped": the simulated servos report this little speed once the brake ramp is over.
constexpr double kStillRadS = 0.02;
// "Did not move": well below any motion a target or mode change would cause.
constexpr double kStillRad = 0.005;
// Slack for one control cycle of timing jitter between two joint-state samples.
constexpr double kStepMarginRad = 0.02;
// The robot configuration's safety timings (deploy/config/robot.default.pbtxt).
constexpr std::int64_t kTargetDeadlineUs = 200 * kMsUs;
constexpr std::int64_t kSafeStateAfterUs = 2 * kSecondUs;
constexpr std::int64_t kMaxTargetAgeUs = 500 * kMsUs;
// The robot times its deadlines from the last target it received, which left the station up to
// a frame interval (≈ 9 ms) before the cut: a deadline can expire that much before cut + limit.
constexpr std::int64_t kLastTargetBeforeCutUs = 20 * kMsUs;
constexpr std::uint16_t kDelayQueue = 7;  // NFQUEUE numbers are per namespace

void SleepUntilWall(std::int64_t wall_us) {
  const std::int64_t left = wall_us - dds::WallClockMicros();
  if (left > 0) std::this_thread::sleep_for(std::chrono::microseconds(left));
}

std::int64_t TimeOf(const json& sample) { return sample.value("time_us", std::int64_t{0}); }

bool Link(const json& status, const char* state) { return status["operator_link"] == state; }

// The harvest gesture each test uses: the scripted operator's own one picks, PINCH never does.
std::string NoPickStationConfig() { return system_testing::NoPickStationConfigFile().string(); }

// `states` with each measured position replaced by its goal: CheckSteps on them checks that
// the commanded goals are continuous (no jump to a stale target), whatever the servos do.
std::vector<handpick_JointState> GoalsOnly(std::vector<handpick_JointState> states) {
  for (handpick_JointState& state : states) {
    for (handpick_ServoState& joint : state.joints) joint.position_rad = joint.goal_rad;
  }
  return states;
}

std::string StepMessage(const StepCheck& steps) {
  return "joint " + std::to_string(steps.worst_joint) + " stepped " +
         std::to_string(steps.worst_step_rad) + " rad, allowed " +
         std::to_string(steps.allowed_rad);
}

// A lossy, delayed link between the two hosts, as named in the figure line.
struct LossyLink {
  const char* robot_id;
  const char* name;  // for the figure line
  double loss;       // each packet, each direction
  DelaySpec delay;   // each direction
};

// What went wrong in one lossy session, by kind (all zero in a good run).
struct LossyRunReport {
  bool finished = false;             // the station printed its summary
  std::uint64_t stale_targets = 0;   // goals from an older or too old target
  std::uint64_t missed_picks = 0;    // harvest gestures without a completed pick
  std::uint64_t double_applied = 0;  // a pick completed twice, more picks than gestures
  std::uint64_t lost_commands = 0;   // the robot's last command seq short of the station's
  std::uint64_t faults = 0;          // faults the robot raised (none is expected)
  std::uint64_t link_lost = 0;       // statuses showing the link lost while tracking
  double oldest_target_ms = 0;       // behind a goal: its true age at the goal write
  double p99_ms = 0;                 // end to end, as the station reports it

  bool clean() const {
    return finished &&
           stale_targets + missed_picks + double_applied + lost_commands + faults + link_lost == 0;
  }
};

class NetworkFaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string problem = NamespaceSupportProblem();
    if (!problem.empty()) GTEST_SKIP() << "network fault tests skipped: " << problem;
    NamespacePair::RemoveStale();
  }

  void TearDown() override { StopHosts(); }

  // Stops every program and removes the two hosts, so the next session starts afresh.
  void StopHosts() {
    // Once per failed session: a later session of the same test must not overwrite its files.
    const int failures = FailedParts();
    if (failures > dumped_failures_ && status_) DumpFeeds();
    dumped_failures_ = failures;
    if (station_) system_testing::Stop(*station_, 10s);
    if (robot_) {
      EXPECT_EQ(system_testing::Stop(*robot_, 15s), 0) << "robot_server did not stop";
    }
    status_.reset();
    joints_.reset();
    harvest_.reset();
    faults_.reset();
    gestures_.reset();
    commands_.reset();
    delay_.reset();
    station_.reset();
    robot_.reset();
    link_.reset();
    net_.reset();
  }

  // The two hosts for `test_case`, robot_server on the robot host with `config_text`, and the
  // monitors beside it; returns once a status reached them.
  void RunLossySession(const LossyLink& link, LossyRunReport* report);
  void RunEstopSession(const LossyLink& link);
  void StartRobotHost(int test_case, const std::string& robot_id, const std::string& config_text) {
    net_ = std::make_unique<NamespacePair>(test_case);
    link_ = std::make_unique<LinkImpairment>(net_->robot_ns(), net_->robot_interface());
    domain_ = handpick::testing::TestDomain(test_case);
    robot_id_ = robot_id;
    robot_config_ = system_testing::WriteTestFile(robot_id + ".pbtxt", config_text);
    robot_ = StartInNamespace(
        net_->robot_ns(), system_testing::RobotServerProgram(),
        ProgramArgs({"--config", robot_config_.string()}, net_->operator_address()));
    status_ = Monitor("robot_status");
    joints_ = Monitor("joint_state");
    harvest_ = Monitor("harvest_event");
    faults_ = Monitor("fault");
    ASSERT_TRUE(status_->WaitFor([](const json&) { return true; }, 30s))
        << "no robot status reached the monitor in the robot's namespace";
  }

  // A monitor of `topic` beside the robot, or with `on_operator_host` beside the station.
  std::unique_ptr<MonitorFeed> Monitor(const std::string& topic, bool on_operator_host = false) {
    const std::string& ns = on_operator_host ? net_->operator_ns() : net_->robot_ns();
    const std::string& self = on_operator_host ? net_->operator_address() : net_->robot_address();
    return std::make_unique<MonitorFeed>(ns, topic, robot_id_, WifiDdsArgs(domain_, self));
  }

  void StartStationHost(const std::vector<std::string>& extra) {
    station_ = StartInNamespace(net_->operator_ns(), system_testing::OperatorStationProgram(),
                                ProgramArgs(extra, net_->robot_address()));
  }

  std::vector<std::string> ProgramArgs(const std::vector<std::string>& extra,
                                       const std::string& peer) const {
    return HostProgramArgs(robot_id_, extra, domain_, peer);
  }

  // The first status stamped at or after `since_us` that passes `test`.
  std::optional<json> WaitStatus(std::int64_t since_us, const MonitorFeed::Test& test,
                                 std::chrono::milliseconds timeout) const {
    return status_->WaitFor([&](const json& s) { return TimeOf(s) >= since_us && test(s); },
                            timeout);
  }

  // Joint states of [from_us, to_us), after waiting until to_us has passed.
  std::vector<handpick_JointState> JointsBetween(std::int64_t from_us, std::int64_t to_us) const {
    SleepUntilWall(to_us + 200 * kMsUs);
    return JointStatesFromJson(joints_->Samples(), from_us, to_us);
  }

  // Failed checks of the running test so far (a session of several adds to them).
  static int FailedParts() {
    const ::testing::TestResult* result =
        ::testing::UnitTest::GetInstance()->current_test_info()->result();
    int failed = 0;
    for (int i = 0; i < result->total_part_count(); ++i)
      failed += result->GetTestPartResult(i).failed();
    return failed;
  }

  // Writes what every monitor saw to TestDirectory(), numbered per dump, for a failure's
  // post-mortem.
  void DumpFeeds() {
    ++dumps_;
    const std::pair<const char*, const MonitorFeed*> feeds[] = {{"robot_status", status_.get()},
                                                                {"joint_state", joints_.get()},
                                                                {"harvest_event", harvest_.get()},
                                                                {"fault", faults_.get()},
                                                                {"gesture_event", gestures_.get()},
                                                                {"operator_command", commands_.get()}};
    for (const auto& [topic, feed] : feeds) {
      if (feed == nullptr) continue;
      std::string text;
      for (const json& sample : feed->Samples()) text += sample.dump() + "\n";
      const auto path = system_testing::WriteTestFile(
          robot_id_ + "-" + std::to_string(dumps_) + "-" + topic + ".ndjson", text);
      std::printf("monitor samples of %s: %s\n", topic, path.c_str());
    }
  }

  std::vector<json> StatusesBetween(std::int64_t from_us, std::int64_t to_us) const {
    std::vector<json> within;
    for (const json& s : status_->Samples()) {
      if (TimeOf(s) >= from_us && TimeOf(s) < to_us) within.push_back(s);
    }
    return within;
  }

  int dumped_failures_ = 0;  // failed parts when the feeds were last written
  int dumps_ = 0;
  std::unique_ptr<NamespacePair> net_;  // first: removed after every process in it is gone
  std::unique_ptr<LinkImpairment> link_;
  std::unique_ptr<ChildProcess> delay_;
  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::filesystem::path robot_config_;
  std::unique_ptr<ChildProcess> robot_;
  std::unique_ptr<ChildProcess> station_;
  std::unique_ptr<MonitorFeed> status_;
  std::unique_ptr<MonitorFeed> joints_;
  std::unique_ptr<MonitorFeed> harvest_;
  std::unique_ptr<MonitorFeed> faults_;
  std::unique_ptr<MonitorFeed> gestures_;
  std::unique_ptr<MonitorFeed> commands_;
};

// The robot follows the hand: picking-ready, tracking on, link up, not waiting for a re-arm.
bool Following(const json& s) {
  return s["mode"] == "MODE_PICKING_READY" && s["tracking_on"] == true && Link(s, "LINK_OK") &&
         s["rearm_required"] == false;
}

// Joint states stamped while the robot followed the hand (between two Following statuses).
std::vector<handpick_JointState> WhileFollowing(const std::vector<json>& statuses,
                                                const std::vector<handpick_JointState>& joints) {
  std::vector<handpick_JointState> following;
  std::size_t next = 1;
  for (const handpick_JointState& j : joints) {
    while (next < statuses.size() && TimeOf(statuses[next]) <= j.time_us) ++next;
    if (next >= statuses.size()) break;
    if (Following(statuses[next - 1]) && Following(statuses[next])) following.push_back(j);
  }
  return following;
}

// The true age (µs) of every target behind a goal: for each joint state whose applied target
// is new, the goal write minus the target's capture, both on the one CLOCK_MONOTONIC the
// namespaces share. Joint-state time minus capture would not do: while the robot holds (the
// hand out of view, or just after a pick) the applied target stays the last one the arm went
// to, and that age grows without any goal coming from it.
std::vector<std::int64_t> AppliedTargetAges(const std::vector<handpick_JointState>& joints) {
  std::vector<std::int64_t> ages;
  std::uint64_t last_seq = 0;
  for (const handpick_JointState& j : joints) {
    if (j.applied_target_seq == last_seq || j.applied_target_capture_mono_us == 0) continue;
    last_seq = j.applied_target_seq;
    ages.push_back(j.goal_write_mono_us - j.applied_target_capture_mono_us);
  }
  return ages;
}

std::int64_t Percentile(std::vector<std::int64_t> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[index];
}

// What one lossy session showed, for the closing figure line.
void PrintLossFigure(const char* link, const json& summary, const json& delayed,
                     std::uint64_t dropped, const std::vector<std::int64_t>& ages,
                     std::uint64_t last_command_seq) {
  const json& latency = summary["latency_ms"];
  std::printf(
      "[figure] %s: end-to-end p50 %.1f ms p99 %.1f ms max %.1f ms "
      "(%llu samples); target age at its goal write p99 %.1f ms; %llu packets dropped, %llu "
      "delayed "
      "(mean %.1f ms, delay tool stall max %.1f ms); %llu picks; last_command_seq %llu\n",
      link, latency["p50"].get<double>(), latency["p99"].get<double>(),
      latency["max"].get<double>(),
      static_cast<unsigned long long>(latency["samples"].get<std::uint64_t>()),
      static_cast<double>(Percentile(ages, 0.99)) / 1000.0,
      static_cast<unsigned long long>(dropped),
      static_cast<unsigned long long>(delayed["held"].get<std::uint64_t>()),
      delayed["mean_delay_ms"].get<double>(), delayed["max_stall_ms"].get<double>(),
      static_cast<unsigned long long>(summary["fruits_picked"].get<std::uint64_t>()),
      static_cast<unsigned long long>(last_command_seq));
}

// Pick refusals the robot reported (a harvest gesture it received but did not act on).
std::uint64_t RefusedPicks(const std::vector<json>& faults) {
  std::uint64_t refused = 0;
  for (const json& f : faults) {
    if (f["code"] == "FAULT_COMMAND_REFUSED" &&
        f["text"].get<std::string>().rfind("command pick refused", 0) == 0) {
      ++refused;
    }
  }
  return refused;
}

// The scripted operator of a lossy session waits 1.2-1.5 s at each fruit after the double tap,
// as a remote operator does until the arm starts the pick. The seed's 0.3-0.6 s pause is shorter
// than a reliable gesture's rare worst case over 20 % loss each way (several heartbeat and
// retransmission rounds); a gesture that arrives after the hand moved on is refused ("tap again
// at the fruit"), rightly, and is not what these sessions measure.
std::string PatientOperatorConfig() {
  return system_testing::WriteTestFile(
             "operator-patient.pbtxt",
             "hand { source { scripted { min_pause_after_tap_s: 1.2 max_pause_after_tap_s: 1.5 } "
             "} }\n")
      .string();
}

// A scripted session over `link`: tracking never counts the link as lost, every command and
// harvest gesture applies exactly once, the applied target never goes back or grows old, the
// arm follows within its limits; prints the figure line.
void NetworkFaultTest::RunLossySession(const LossyLink& link, LossyRunReport* report) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(0, link.robot_id, system_testing::kQuickRobotConfig));
  // Beside the station: the gestures as sent (its link to the station is not impaired).
  gestures_ = Monitor("gesture_event", /*on_operator_host=*/true);
  link_->AddRandomLoss(link.loss);
  delay_ = link_->AddDelay(kDelayQueue, link.delay, 150);
  const std::int64_t start_us = dds::WallClockMicros();
  // Auto-start sends two commands (ready, tracking on), the script two more before the first
  // pick (the robot refuses speed changes during one); gestures share their sequence numbers.
  constexpr std::uint64_t kCommandsSent = 4;
  StartStationHost({"--fruits", "3", "--auto-start", "--exit-when-done", "--duration", "100",
                    "--json", "--config", PatientOperatorConfig(), "--commands",
                    "0.3:speed=0.7,0.6:speed=1"});
  const std::optional<json> summary = system_testing::ReadJsonLine(*station_, 130s);
  ASSERT_TRUE(summary.has_value()) << "operator_station printed no summary:\n"
                                   << station_->output();
  report->finished = true;
  EXPECT_EQ(station_->WaitForExit(10s), 0);
  const std::int64_t end_us = dds::WallClockMicros();
  SleepUntilWall(end_us + kSecondUs);  // the last status and events reach the monitors
  delay_->Signal(SIGTERM);
  const std::optional<json> delayed = system_testing::ReadJsonLine(*delay_, 10s);

  // The impairment was real: packets were dropped and held as configured.
  const std::uint64_t dropped = link_->RandomlyDropped();
  EXPECT_GT(static_cast<double>(dropped), 500 * link.loss)
      << "the random-loss rules dropped almost nothing";
  ASSERT_TRUE(delayed.has_value()) << "handpick-netem-delay printed no summary";
  EXPECT_GT((*delayed)["held"].get<std::uint64_t>(), 1000u) << delayed->dump();
  EXPECT_NEAR((*delayed)["mean_delay_ms"].get<double>(), link.delay.mean_ms, 2.0)
      << delayed->dump();

  // Tracking continued: the link never counted as lost while the station ran.
  const auto tracking = WaitStatus(
      start_us, [](const json& s) { return s["tracking_on"] == true; }, 0ms);
  ASSERT_TRUE(tracking.has_value()) << "tracking was never switched on";
  const auto statuses = StatusesBetween(TimeOf(*tracking), end_us - 500 * kMsUs);
  for (const json& s : statuses) {
    const bool kept = Link(s, "LINK_OK") && s["rearm_required"] == false;
    EXPECT_TRUE(kept) << "the robot lost the operator (" << link.name << "): " << s.dump();
    report->link_lost += !kept;
  }
  // No fault while the station ran (its exit is a link loss the robot reports).
  for (const json& f : faults_->Samples()) {
    if (TimeOf(f) < TimeOf(*tracking) || TimeOf(f) >= end_us - 500 * kMsUs) continue;
    ADD_FAILURE() << "the robot raised a fault: " << f.dump();
    ++report->faults;
  }

  // Every harvest gesture had exactly one effect on the robot: one completed pick each, no
  // pick twice, none aborted, and no gesture refused (which a lost link would cause).
  const std::uint64_t harvest_gestures = (*summary)["harvest_gestures"].get<std::uint64_t>();
  EXPECT_TRUE((*summary)["robot_seen"].get<bool>());
  EXPECT_GE(harvest_gestures, 1u) << summary->dump();
  std::set<std::uint64_t> completed;
  for (const json& e : harvest_->Samples()) {
    if (e["outcome"] == "OUTCOME_COMPLETED") {
      const bool first = completed.insert(e["pick_number"].get<std::uint64_t>()).second;
      EXPECT_TRUE(first) << "pick " << e["pick_number"] << " completed twice";
      report->double_applied += !first;
    }
    EXPECT_NE(e["outcome"], "OUTCOME_ABORTED") << e.dump();
    report->missed_picks += e["outcome"] == "OUTCOME_ABORTED";
  }
  const std::uint64_t refused = RefusedPicks(faults_->Samples());
  EXPECT_EQ(completed.size() + refused, harvest_gestures) << "a harvest gesture was lost";
  EXPECT_EQ(refused, 0u) << "harvest gestures refused after a link loss";
  if (completed.size() < harvest_gestures)
    report->missed_picks += harvest_gestures - completed.size();
  if (completed.size() > harvest_gestures)
    report->double_applied += completed.size() - harvest_gestures;
  EXPECT_EQ((*summary)["fruits_picked"].get<std::uint64_t>(), completed.size()) << summary->dump();

  // No command or gesture was lost at the end: the robot's last sequence number is the
  // station's last (commands and gestures share one sequence), and the last speed holds.
  std::uint64_t harvest_sent = 0;
  for (const json& g : gestures_->Samples()) harvest_sent += g["kind"] == "GESTURE_HARVEST";
  EXPECT_EQ(harvest_sent, harvest_gestures) << "the station-side monitor missed gestures";
  const std::vector<json> all_statuses = status_->Samples();
  ASSERT_FALSE(all_statuses.empty());
  const json& last = all_statuses.back();
  const std::uint64_t last_seq = last["last_command_seq"].get<std::uint64_t>();
  EXPECT_EQ(last_seq, kCommandsSent + gestures_->size());
  if (last_seq < kCommandsSent + gestures_->size()) {
    report->lost_commands += kCommandsSent + gestures_->size() - last_seq;
  }
  EXPECT_EQ(last["fruit_count"].get<std::uint64_t>(), completed.size());
  EXPECT_DOUBLE_EQ(last["speed_fraction"].get<double>(), 1.0) << "the last speed command is lost";

  // Targets converge to the latest: the applied target never goes back to an older one (the
  // delay reorders packets), and no goal comes from a target older than max_target_age.
  const auto joints = JointStatesFromJson(joints_->Samples(), TimeOf(*tracking), end_us);
  ASSERT_GT(joints.size(), 200u);
  for (std::size_t i = 1; i < joints.size(); ++i) {
    const bool newer = joints[i].applied_target_seq >= joints[i - 1].applied_target_seq;
    EXPECT_TRUE(newer) << "an older target was applied after a newer one at " << joints[i].time_us;
    report->stale_targets += !newer;
  }
  const std::vector<std::int64_t> ages = AppliedTargetAges(joints);
  ASSERT_GT(ages.size(), 100u) << "too few targets reached the servos";
  EXPECT_LT(*std::max_element(ages.begin(), ages.end()), kMaxTargetAgeUs)
      << "a goal came from a stale target";
  report->stale_targets += static_cast<std::uint64_t>(std::count_if(
      ages.begin(), ages.end(), [](std::int64_t age) { return age >= kMaxTargetAgeUs; }));
  report->oldest_target_ms =
      static_cast<double>(*std::max_element(ages.begin(), ages.end())) / 1000;

  // The arm followed smoothly: no step beyond its limits while following, goals continuous.
  const auto following = WhileFollowing(statuses, joints);
  EXPECT_GT(MaxDrift(following), 0.05) << "the arm did not follow the hand";
  const auto speeds = ConfiguredJointSpeeds(robot_config_);
  const StepCheck steps = CheckSteps(following, speeds, kStepMarginRad);
  EXPECT_LE(steps.excess_rad, 0.0) << "while following: " << StepMessage(steps);
  const StepCheck goal_steps = CheckSteps(GoalsOnly(joints), speeds, kStepMarginRad);
  EXPECT_LE(goal_steps.excess_rad, 0.0) << "goals: " << StepMessage(goal_steps);

  const json& latency = (*summary)["latency_ms"];
  EXPECT_GT(latency["samples"].get<std::uint64_t>(), 20u);
  EXPECT_LT(latency["p99"].get<double>(), 500.0) << "end-to-end p99 past any usable bound";
  report->p99_ms = latency["p99"].get<double>();
  PrintLossFigure(link.name, *summary, *delayed, dropped, ages, last_seq);
}

// How many lossy sessions in a row: 1 in CI; the bench network_lossy_twenty_runs sets
// HANDPICK_LOSSY_RUNS=20.
int LossyRuns() {
  const char* runs = std::getenv("HANDPICK_LOSSY_RUNS");
  return runs == nullptr ? 1 : std::max(1, std::atoi(runs));
}

// One line per session and the totals, by kind of failure.
void PrintLossyRuns(const std::vector<LossyRunReport>& reports) {
  LossyRunReport total;
  std::size_t clean = 0;
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const LossyRunReport& r = reports[i];
    std::printf(
        "[run %zu] %s: stale targets %llu, missed picks %llu, double-applied %llu, lost "
        "commands %llu, faults %llu, link-lost statuses %llu; oldest target behind a goal "
        "%.1f ms, end-to-end p99 %.1f ms\n",
        i + 1,
        !r.finished ? "DID NOT FINISH"
        : r.clean() ? "clean"
                    : "FAILED",
        static_cast<unsigned long long>(r.stale_targets),
        static_cast<unsigned long long>(r.missed_picks),
        static_cast<unsigned long long>(r.double_applied),
        static_cast<unsigned long long>(r.lost_commands), static_cast<unsigned long long>(r.faults),
        static_cast<unsigned long long>(r.link_lost), r.oldest_target_ms, r.p99_ms);
    clean += r.clean();
    total.stale_targets += r.stale_targets;
    total.missed_picks += r.missed_picks;
    total.double_applied += r.double_applied;
    total.lost_commands += r.lost_commands;
    total.faults += r.faults;
    total.link_lost += r.link_lost;
    total.oldest_target_ms = std::max(total.oldest_target_ms, r.oldest_target_ms);
    total.p99_ms = std::max(total.p99_ms, r.p99_ms);
  }
  std::printf(
      "[figure] %zu of %zu lossy sessions clean; in all: stale targets %llu, missed picks %llu, "
      "double-applied %llu, lost commands %llu, faults %llu, link-lost statuses %llu; oldest "
      "target behind a goal %.1f ms; worst end-to-end p99 %.1f ms\n",
      clean, reports.size(), static_cast<unsigned long long>(total.stale_targets),
      static_cast<unsigned long long>(total.missed_picks),
      static_cast<unsigned long long>(total.double_applied),
      static_cast<unsigned long long>(total.lost_commands),
      static_cast<unsigned long long>(total.faults),
      static_cast<unsigned long long>(total.link_lost), total.oldest_target_ms, total.p99_ms);
}

TEST_F(NetworkFaultTest, TwentyPercentLossAndDelayKeepTrackingAndDeliverEveryCommandOnce) {
  std::vector<LossyRunReport> reports;
  for (int run = 0; run < LossyRuns(); ++run) {
    SCOPED_TRACE("lossy session " + std::to_string(run + 1));
    // Another delay draw each session; the random loss differs anyway.
    const LossyLink link{"net-lossy",
                         "loss 20% + delay 30±10 ms",
                         0.2,
                         {.mean_ms = 30, .jitter_ms = 10, .seed = 6u + static_cast<unsigned>(run)}};
    LossyRunReport& report = reports.emplace_back();
    RunLossySession(link, &report);
    StopHosts();
  }
  if (reports.size() > 1) PrintLossyRuns(reports);
}

// A remote orchard over 4G: 60 ± 20 ms each way (a 120 ms round trip), 2 % loss.
TEST_F(NetworkFaultTest, AFourGLinkKeepsTrackingAndDeliversEveryCommandOnce) {
  LossyRunReport report;
  RunLossySession({"net-4g",
                   "4G: loss 2% + delay 60±20 ms each way",
                   0.02,
                   {.mean_ms = 60, .jitter_ms = 20, .seed = 8}},
                  &report);
}

// Monitors on the other host read the watchers' copy of each stream (dds::WatchedWriter): the
// robot's joint states beside the station, the station's targets and hand frames beside the
// robot.
TEST_F(NetworkFaultTest, WatchersAcrossTheLinkReceiveTheirCopyOfEveryStream) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(7, "net-watchers", system_testing::kQuickRobotConfig));
  const auto joints_far = Monitor("joint_state", /*on_operator_host=*/true);
  const auto targets_far = Monitor("target_pose");
  const auto hands_far = Monitor("hand_frame");
  StartStationHost({"--auto-start", "--duration", "60"});
  const auto from_this_robot = [&](const json& s) { return s["robot_id"] == robot_id_; };
  EXPECT_TRUE(joints_far->WaitFor(from_this_robot, 30s))
      << "no joint state reached the monitor beside the station";
  EXPECT_TRUE(targets_far->WaitFor(from_this_robot, 30s))
      << "no target reached the monitor beside the robot";
  EXPECT_TRUE(hands_far->WaitFor(from_this_robot, 30s))
      << "no hand frame reached the monitor beside the robot";
}

TEST_F(NetworkFaultTest, AFiveSecondCutMidTrackingHoldsGoesSafeAndWaitsForReArm) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(1, "net-cut", system_testing::kQuickRobotConfig));
  // The script's clock starts once tracking is on: the cut is at ~3 s, the link back at ~8 s,
  // the re-arm at 14 s, so targets flow for seconds before it.
  // Many fruits, so the scripted hand still moves after the re-arm (none is picked).
  StartStationHost({"--fruits", "20", "--auto-start", "--duration", "30", "--config",
                    NoPickStationConfig(), "--commands", "14:re-arm"});
  const auto tracking = WaitStatus(
      0, [](const json& s) { return s["tracking_on"] == true; }, 90s);
  ASSERT_TRUE(tracking.has_value()) << "the station never switched tracking on";
  SleepUntilWall(TimeOf(*tracking) + 3 * kSecondUs);
  const std::int64_t cut_us = dds::WallClockMicros();
  link_->Cut();
  SleepUntilWall(cut_us + 5 * kSecondUs);
  const std::int64_t restore_us = dds::WallClockMicros();
  link_->Restore();

  // Lost (holding) within the deadline, then timed out (safe state) after safe_state_after.
  const auto fault = faults_->WaitFor(
      [&](const json& f) { return f["code"] == "FAULT_OPERATOR_LINK_LOST" && TimeOf(f) >= cut_us; },
      5s);
  ASSERT_TRUE(fault.has_value()) << "no FAULT_OPERATOR_LINK_LOST after the cut";
  const std::int64_t detection_us = TimeOf(*fault) - cut_us;
  EXPECT_GE(detection_us, kTargetDeadlineUs / 2) << "reported before the deadline could pass";
  EXPECT_LT(detection_us, kTargetDeadlineUs + 800 * kMsUs) << fault->dump();
  const auto lost = WaitStatus(
      cut_us, [](const json& s) { return Link(s, "LINK_LOST"); }, 5s);
  ASSERT_TRUE(lost.has_value()) << "the status never showed LINK_LOST";
  const auto timed_out = WaitStatus(
      cut_us, [](const json& s) { return Link(s, "LINK_TIMED_OUT"); }, 5s);
  ASSERT_TRUE(timed_out.has_value()) << "the status never showed LINK_TIMED_OUT (safe state)";
  EXPECT_GE(TimeOf(*timed_out) - cut_us, kSafeStateAfterUs - kLastTargetBeforeCutUs)
      << "safe state before its time";
  EXPECT_LT(TimeOf(*timed_out) - cut_us, kSafeStateAfterUs + kSecondUs);

  // The arm stopped and held for the rest of the cut.
  const auto held = JointsBetween(cut_us + kSecondUs, restore_us);
  ASSERT_GE(held.size(), 50u);
  EXPECT_LT(MaxAbsVelocity(held), kStillRadS);
  EXPECT_LT(MaxDrift(held), kStillRad);

  // Back: the link is up with targets flowing, but the arm waits for the re-arm.
  const auto back = WaitStatus(
      restore_us, [](const json& s) { return Link(s, "LINK_OK"); }, 15s);
  ASSERT_TRUE(back.has_value()) << "the link never came back after the cut";
  EXPECT_TRUE((*back)["rearm_required"].get<bool>()) << "the link came back already re-armed";
  const auto rearmed = WaitStatus(
      restore_us, [](const json& s) { return s["rearm_required"] == false && Link(s, "LINK_OK"); },
      20s);
  ASSERT_TRUE(rearmed.has_value()) << "the re-arm was not applied";
  EXPECT_GT(TimeOf(*rearmed) - TimeOf(*back), kSecondUs) << "too short a window to prove waiting";
  const auto waiting = JointsBetween(cut_us + kSecondUs, TimeOf(*rearmed) - 200 * kMsUs);
  EXPECT_LT(MaxDrift(waiting), kStillRad) << "the arm moved to a target before the re-arm";

  // Then it follows again, with no step beyond its speed limits anywhere in the run.
  const auto following =
      JointsBetween(TimeOf(*rearmed) - 200 * kMsUs, TimeOf(*rearmed) + 3 * kSecondUs);
  EXPECT_GT(MaxDrift(following), 0.05) << "the arm did not follow the hand after the re-arm";
  const auto speeds = ConfiguredJointSpeeds(robot_config_);
  const StepCheck follow_steps = CheckSteps(following, speeds, kStepMarginRad);
  EXPECT_LE(follow_steps.excess_rad, 0.0) << "after the re-arm: " << StepMessage(follow_steps);
  const auto run =
      JointStatesFromJson(joints_->Samples(), TimeOf(*tracking), TimeOf(*rearmed) + 3 * kSecondUs);
  const StepCheck steps = CheckSteps(GoalsOnly(run), speeds, kStepMarginRad);
  EXPECT_LE(steps.excess_rad, 0.0) << "goals: " << StepMessage(steps);
  std::printf(
      "[figure] 5 s cut mid-tracking: link lost reported after %.0f ms (status LINK_LOST at "
      "%.0f ms), safe state at %.0f ms; drift while cut %.4f rad; re-arm %.1f s after the link "
      "came back, worst step excess %.4f rad\n",
      static_cast<double>(detection_us) / 1000.0,
      static_cast<double>(TimeOf(*lost) - cut_us) / 1000.0,
      static_cast<double>(TimeOf(*timed_out) - cut_us) / 1000.0, MaxDrift(held),
      static_cast<double>(TimeOf(*rearmed) - TimeOf(*back)) / 1e6, steps.excess_rad);
}

// The oldest target behind any goal written in `joints`.
std::int64_t OldestAppliedTargetUs(const std::vector<handpick_JointState>& joints) {
  const std::vector<std::int64_t> ages = AppliedTargetAges(joints);
  return ages.empty() ? 0 : *std::max_element(ages.begin(), ages.end());
}

// Wi-Fi that buffers, then delivers everything in a burst: the link holds every packet for
// 1.5 s and drains them in 0.4 s (released all in one instant, the reader's latest-wins history
// could hold only fresh ones when the robot takes, and no old one would ever be seen). In order
// and unique, the held targets pass every sequence rule; their age on the robot's clock refuses
// those past safety.max_target_age_ms. The arm holds as on a link loss, the late ones are
// counted, and it follows only after a re-arm.
TEST_F(NetworkFaultTest, ABurstOfHeldTargetsIsRefusedAsLateAndTheArmWaitsForReArm) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(4, "net-burst", system_testing::kQuickRobotConfig));
  StartStationHost({"--fruits", "20", "--auto-start", "--duration", "30", "--config",
                    NoPickStationConfig(), "--commands", "12:re-arm"});
  const auto tracking = WaitStatus(
      0, [](const json& s) { return s["tracking_on"] == true; }, 90s);
  ASSERT_TRUE(tracking.has_value()) << "the station never switched tracking on";
  SleepUntilWall(TimeOf(*tracking) + 3 * kSecondUs);
  const std::int64_t hold_us = dds::WallClockMicros();
  delay_ = link_->AddDelay(kDelayQueue,
                           {.mean_ms = 1500, .jitter_ms = 0, .seed = 4, .drain_ms = 400}, 20);
  std::this_thread::sleep_for(1500ms);
  delay_->Signal(SIGTERM);  // the tool releases everything it still holds, over 0.4 s
  const std::int64_t release_us = dds::WallClockMicros();
  const std::optional<json> delayed = system_testing::ReadJsonLine(*delay_, 10s);
  ASSERT_TRUE(delayed.has_value()) << "handpick-netem-delay printed no summary";
  EXPECT_GT((*delayed)["held"].get<std::uint64_t>(), 100u) << delayed->dump();

  // Reported: the hold as a lost link, the burst's old targets as late.
  const auto lost = WaitStatus(
      hold_us, [](const json& s) { return Link(s, "LINK_LOST"); }, 5s);
  ASSERT_TRUE(lost.has_value()) << "the hold was not reported as a lost link";
  // While the burst drains, the newest target the robot takes each cycle is still old: each
  // one refused counts.
  const auto late = WaitStatus(
      release_us, [](const json& s) { return s["targets_late"].get<std::uint64_t>() > 0; }, 5s);
  ASSERT_TRUE(late.has_value()) << "the burst's late targets were not counted";

  // The arm held from the loss to the re-arm, then followed again.
  const auto rearmed = WaitStatus(
      release_us, [](const json& s) { return s["rearm_required"] == false && Link(s, "LINK_OK"); },
      20s);
  ASSERT_TRUE(rearmed.has_value()) << "the re-arm was not applied";
  const auto held = JointsBetween(TimeOf(*lost) + 500 * kMsUs, TimeOf(*rearmed) - 200 * kMsUs);
  ASSERT_GE(held.size(), 50u);
  EXPECT_LT(MaxDrift(held), kStillRad) << "the arm moved before the re-arm";
  const auto after = JointsBetween(TimeOf(*rearmed), TimeOf(*rearmed) + 3 * kSecondUs);
  EXPECT_GT(MaxDrift(after), 0.05) << "the arm did not follow the hand after the re-arm";

  // No goal anywhere in the run came from a target older than the limit.
  const auto run = JointsBetween(TimeOf(*tracking), TimeOf(*rearmed) + 3 * kSecondUs);
  const std::int64_t oldest_us = OldestAppliedTargetUs(run);
  EXPECT_LE(oldest_us, kMaxTargetAgeUs) << "a goal came from a target that old";
  std::printf(
      "[figure] 1.5 s hold then burst: %llu packets held, link lost at %.0f ms, %llu targets "
      "refused as late, oldest target behind a goal %.1f ms (limit %.0f ms), re-armed after "
      "%.1f s\n",
      static_cast<unsigned long long>((*delayed)["held"].get<std::uint64_t>()),
      static_cast<double>(TimeOf(*lost) - hold_us) / 1000.0,
      static_cast<unsigned long long>((*late)["targets_late"].get<std::uint64_t>()),
      static_cast<double>(oldest_us) / 1000.0, static_cast<double>(kMaxTargetAgeUs) / 1000.0,
      static_cast<double>(TimeOf(*rearmed) - release_us) / 1e6);
}

// Wi-Fi buffering that builds up without a gap: the link's delay grows by 100 ms per second
// while targets keep arriving in order, so no deadline trips. Only their age on the robot's
// clock can tell: past safety.max_target_age_ms they are refused, the robot holds as on a link
// loss, and no goal comes from a target older than the limit (before: it followed them).
TEST_F(NetworkFaultTest, ADelayThatGrowsPastTheMaximumAgeIsRefusedNotFollowed) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(5, "net-ramp", system_testing::kQuickRobotConfig));
  StartStationHost(
      {"--fruits", "20", "--auto-start", "--duration", "30", "--config", NoPickStationConfig()});
  const auto tracking = WaitStatus(
      0, [](const json& s) { return s["tracking_on"] == true; }, 90s);
  ASSERT_TRUE(tracking.has_value()) << "the station never switched tracking on";
  SleepUntilWall(TimeOf(*tracking) + 2 * kSecondUs);
  const std::int64_t ramp_us = dds::WallClockMicros();
  delay_ = link_->AddDelay(kDelayQueue,
                           {.mean_ms = 5, .jitter_ms = 0, .seed = 5, .ramp_ms_per_s = 100}, 8);
  const auto lost = WaitStatus(
      ramp_us, [](const json& s) { return Link(s, "LINK_LOST"); }, 15s);
  ASSERT_TRUE(lost.has_value()) << "the robot kept following a stream that grew late";
  const auto late = WaitStatus(
      ramp_us, [](const json& s) { return s["targets_late"].get<std::uint64_t>() > 0; }, 5s);
  ASSERT_TRUE(late.has_value()) << "no target was refused as late";
  const std::int64_t lost_after_us = TimeOf(*lost) - ramp_us;
  EXPECT_GT(lost_after_us, 3 * kSecondUs) << "lost before the delay reached the limit: a gap?";

  // Followed while the delay was below the limit; never a goal from an older target.
  const auto run = JointsBetween(TimeOf(*tracking), TimeOf(*lost) + 2 * kSecondUs);
  const std::int64_t oldest_us = OldestAppliedTargetUs(run);
  // One control cycle between the robot's intake and the goal write.
  EXPECT_LE(oldest_us, kMaxTargetAgeUs + 20 * kMsUs) << "a goal came from a target that old";
  EXPECT_GT(oldest_us, kMaxTargetAgeUs / 2) << "the delay never grew: the test tested nothing";
  const auto held = JointsBetween(TimeOf(*lost) + 500 * kMsUs, TimeOf(*lost) + 2 * kSecondUs);
  EXPECT_LT(MaxDrift(held), kStillRad) << "the arm moved after the targets grew late";
  std::printf(
      "[figure] delay growing 100 ms/s: link lost after %.1f s (delay ≈ %.0f ms), %llu targets "
      "refused as late, oldest target behind a goal %.1f ms (limit %.0f ms)\n",
      static_cast<double>(lost_after_us) / 1e6, 5.0 + static_cast<double>(lost_after_us) / 1e4,
      static_cast<unsigned long long>((*late)["targets_late"].get<std::uint64_t>()),
      static_cast<double>(oldest_us) / 1000.0, static_cast<double>(kMaxTargetAgeUs) / 1000.0);
}

// The emergency stop on a lossy link with the command path full: 10 stops, each followed by
// a reset, among speed commands every 100 ms. Each stop must latch the robot, whatever was
// lost or queued before it (its own writer, applied first, outside the sequence gate).
// Latency: the command's time_us (when the station sent it) to the first status showing the
// e-stop latched, both on this one machine's wall clock.
void NetworkFaultTest::RunEstopSession(const LossyLink& link) {
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(6, link.robot_id, system_testing::kQuickRobotConfig));
  commands_ = Monitor("operator_command", /*on_operator_host=*/true);
  link_->AddRandomLoss(link.loss);
  delay_ = link_->AddDelay(kDelayQueue, link.delay, 120);
  constexpr int kStops = 10;
  std::string script;
  for (int tenth = 5; tenth < 10 * (2 * kStops + 1); ++tenth) {
    if (!script.empty()) script += ",";
    const double at_s = tenth / 10.0;
    if (tenth % 20 == 10) {
      script += std::to_string(at_s) + ":e-stop";
    } else if (tenth % 20 == 0) {
      script += std::to_string(at_s) + ":reset";
    } else {
      script += std::to_string(at_s) + ":speed=" + (tenth % 2 == 0 ? "0.6" : "0.9");
    }
  }
  StartStationHost({"--fruits", "20", "--auto-start", "--duration", "60", "--config",
                    NoPickStationConfig(), "--commands", script});
  ASSERT_TRUE(WaitStatus(
      0, [](const json& s) { return s["tracking_on"] == true; }, 90s))
      << "the station never switched tracking on";
  std::this_thread::sleep_for(std::chrono::seconds(2 * kStops + 3));

  std::vector<std::int64_t> latencies;
  const std::vector<json> statuses = status_->Samples();
  for (const json& c : commands_->Samples()) {
    if (c["kind"] != "CMD_EMERGENCY_STOP") continue;
    const std::int64_t sent_us = TimeOf(c);
    const auto before = std::find_if(statuses.rbegin(), statuses.rend(),
                                     [&](const json& s) { return TimeOf(s) < sent_us; });
    ASSERT_TRUE(before != statuses.rend() && before->at("estop_latched") == false)
        << "the reset before e-stop #" << c["seq"] << " had not released the robot";
    const auto latched = WaitStatus(
        sent_us, [](const json& s) { return s["estop_latched"] == true; }, 0ms);
    ASSERT_TRUE(latched.has_value()) << "e-stop #" << c["seq"] << " never latched the robot";
    latencies.push_back(TimeOf(*latched) - sent_us);
  }
  ASSERT_EQ(latencies.size(), static_cast<std::size_t>(kStops)) << "the station sent fewer stops";
  EXPECT_LT(*std::max_element(latencies.begin(), latencies.end()), 2 * kSecondUs);
  std::printf(
      "[figure] e-stop on %s, a command every 100 ms: %d stops, key -> "
      "EMERGENCY_STOP p50 %.1f ms, p99 %.1f ms, max %.1f ms; %llu packets dropped\n",
      link.name, kStops, static_cast<double>(Percentile(latencies, 0.5)) / 1000.0,
      static_cast<double>(Percentile(latencies, 0.99)) / 1000.0,
      static_cast<double>(*std::max_element(latencies.begin(), latencies.end())) / 1000.0,
      static_cast<unsigned long long>(link_->RandomlyDropped()));
}

TEST_F(NetworkFaultTest, EveryEmergencyStopLatchesOnALossyLinkWithTheCommandPathFull) {
  RunEstopSession(
      {"net-estop", "20% loss + 30±10 ms", 0.2, {.mean_ms = 30, .jitter_ms = 10, .seed = 8}});
}

TEST_F(NetworkFaultTest, EveryEmergencyStopLatchesOnAFourGLinkWithTheCommandPathFull) {
  RunEstopSession({"net-estop-4g",
                   "4G (2% loss + 60±20 ms each way)",
                   0.02,
                   {.mean_ms = 60, .jitter_ms = 20, .seed = 9}});
}

// A cut while the automatic pick runs, for each setting of safety.pick_on_link_loss.
struct PickCutCase {
  const char* policy;   // safety.pick_on_link_loss
  const char* outcome;  // the harvest event that must end the pick
  int test_case;
  const char* robot_id;
};

// Names the case in failure messages (gtest would print the struct's bytes).
void PrintTo(const PickCutCase& c, std::ostream* out) { *out << c.policy << " -> " << c.outcome; }

class NetworkPickCutTest : public NetworkFaultTest,
                           public ::testing::WithParamInterface<PickCutCase> {};

TEST_P(NetworkPickCutTest, ACutMidPickEndsThePickAsConfiguredAndReportsIt) {
  const PickCutCase& c = GetParam();
  ASSERT_NO_FATAL_FAILURE(StartRobotHost(c.test_case, c.robot_id,
                                         std::string(system_testing::kQuickRobotConfig) +
                                             "safety { pick_on_link_loss: " + c.policy + " }\n"));
  StartStationHost({"--fruits", "1", "--auto-start", "--duration", "60"});
  const auto picking = WaitStatus(
      0, [](const json& s) { return s["mode"] == "MODE_HARVESTING"; }, 90s);
  ASSERT_TRUE(picking.has_value()) << "the robot never started a pick";
  const std::int64_t cut_us = dds::WallClockMicros();
  link_->Cut();

  const auto ended = harvest_->WaitFor(
      [&](const json& e) {
        return e["outcome"] != "OUTCOME_STARTED" && TimeOf(e) >= TimeOf(*picking);
      },
      20s);
  ASSERT_TRUE(ended.has_value()) << "the pick never ended during the cut";
  EXPECT_EQ((*ended)["outcome"], c.outcome) << ended->dump();
  EXPECT_GT(TimeOf(*ended) - cut_us, kTargetDeadlineUs - kLastTargetBeforeCutUs)
      << "the pick ended before the robot could notice the cut: not a cut mid-pick";
  // The status and harvest monitors are two feeds: the status may arrive a little later.
  const auto lost = WaitStatus(
      cut_us, [](const json& s) { return Link(s, "LINK_LOST"); }, 3s);
  ASSERT_TRUE(lost.has_value()) << "the status never showed the link lost";
  EXPECT_LE(TimeOf(*lost), TimeOf(*ended)) << "the link loss was noticed only after the pick";
  if (std::string(c.outcome) == "OUTCOME_ABORTED") {
    EXPECT_NE((*ended)["reason"].get<std::string>().find("link"), std::string::npos)
        << ended->dump();
  }

  // After the pick the arm holds, the cutter off, until the link is back; then it waits.
  const auto held = JointsBetween(TimeOf(*ended) + kSecondUs, TimeOf(*ended) + 3 * kSecondUs);
  ASSERT_GE(held.size(), 50u);
  EXPECT_LT(MaxAbsVelocity(held), kStillRadS);
  EXPECT_LT(MaxDrift(held), kStillRad);
  for (const handpick_JointState& j : held)
    EXPECT_FALSE(j.cutter_on) << "cutter on at " << j.time_us;
  const std::int64_t restore_us = dds::WallClockMicros();
  link_->Restore();
  const auto back = WaitStatus(
      restore_us, [](const json& s) { return Link(s, "LINK_OK"); }, 15s);
  ASSERT_TRUE(back.has_value()) << "the link never came back after the cut";
  EXPECT_TRUE((*back)["rearm_required"].get<bool>());
  const bool completed = std::string(c.outcome) == "OUTCOME_COMPLETED";
  EXPECT_EQ((*back)["fruit_count"].get<std::uint64_t>(), completed ? 1u : 0u) << back->dump();
  EXPECT_EQ((*back)["picks_aborted"].get<std::uint64_t>(), completed ? 0u : 1u) << back->dump();

  const auto run = JointsBetween(TimeOf(*picking) - kSecondUs, TimeOf(*ended) + 3 * kSecondUs);
  const StepCheck steps =
      CheckSteps(GoalsOnly(run), ConfiguredJointSpeeds(robot_config_), kStepMarginRad);
  EXPECT_LE(steps.excess_rad, 0.0) << "goals: " << StepMessage(steps);
  std::printf(
      "[figure] cut mid-pick, %s: %s %.0f ms after the cut (%s), link lost reported at %.0f ms; "
      "drift while held %.4f rad, worst step excess %.4f rad\n",
      c.policy, (*ended)["outcome"].get<std::string>().c_str(),
      static_cast<double>(TimeOf(*ended) - cut_us) / 1000.0,
      (*ended)["reason"].get<std::string>().c_str(),
      static_cast<double>(TimeOf(*lost) - cut_us) / 1000.0, MaxDrift(held), steps.excess_rad);
}

INSTANTIATE_TEST_SUITE_P(
    PickOnLinkLoss, NetworkPickCutTest,
    ::testing::Values(PickCutCase{"PICK_COMPLETE", "OUTCOME_COMPLETED", 2, "net-pick-complete"},
                      PickCutCase{"PICK_ABORT", "OUTCOME_ABORTED", 3, "net-pick-abort"}),
    [](const ::testing::TestParamInfo<PickCutCase>& info) {
      return std::string(info.param.policy) == "PICK_ABORT" ? "Abort" : "Complete";
    });

}  // namespace
}  // namespace handpick::network_testing
