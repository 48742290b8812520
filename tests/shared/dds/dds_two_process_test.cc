// Two real processes over real DDS on loopback: this test and tests/shared/dds/dds_test_peer.
// Timing asserts are safety bounds only (generous for a loaded 2-core machine).
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <set>

#include "shared/dds/reader.h"
#include "shared/dds/sequence_gate.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/wire_version.h"
#include "tests/support/child_process.h"
#include "tests/support/dds_test_env.h"

namespace handpick::dds {
namespace {

using namespace std::chrono_literals;
using handpick::testing::ChildProcess;

class TwoProcessTest : public ::testing::Test {
 protected:
  // Each test case gets its own domain so a killed peer of one never lingers in the next.
  Participant Join(int test_case) {
    domain_ = handpick::testing::TestDomain(test_case);
    return MakeParticipant(handpick::testing::LoopbackFlags(domain_));
  }
  std::unique_ptr<ChildProcess> StartPeer(std::vector<std::string> args) {
    const auto dds_args = handpick::testing::LoopbackArgs(domain_);
    args.insert(args.end(), dds_args.begin(), dds_args.end());
    return std::make_unique<ChildProcess>(handpick::testing::TestPeerPath(), args);
  }
  std::uint32_t domain_ = 0;
};

// Polls `reader`'s liveliness until `alive` writers are alive or `timeout`; true if reached.
template <class T>
bool WaitForAlive(const Reader<T>& reader, std::uint32_t alive, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto status = reader.Liveliness();
    if (status.ok() && status->alive_count == alive) return true;
    std::this_thread::sleep_for(2ms);
  }
  return false;
}

TEST_F(TwoProcessTest, ReliableCommandsArriveExactlyOnceInOrder) {
  const Participant participant = Join(0);
  Reader<handpick_OperatorCommand> reader(participant, {.robot_id = "arm1"});
  WaitSet waitset(participant);
  waitset.AttachData(reader.handle(), 1);
  constexpr int kCount = 600;
  auto peer =
      StartPeer({"--mode", "commands", "--robots", "arm1", "--count", std::to_string(kCount)});
  SequenceGate gate;
  std::vector<std::uint64_t> seqs;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (seqs.size() < kCount && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(waitset.Wait(200ms).ok());
    const auto taken = reader.Take();
    ASSERT_TRUE(taken.ok()) << taken.status().ToString();
    for (const auto& command : taken->samples) {
      const GateDecision decision = gate.Admit(command);
      EXPECT_EQ(decision.verdict, GateVerdict::kAccepted)
          << "seq " << command.seq << ": " << GateVerdictName(decision.verdict);
      seqs.push_back(command.seq);
    }
  }
  ASSERT_EQ(seqs.size(), static_cast<std::size_t>(kCount)) << peer->output();
  for (int i = 0; i < kCount; ++i) EXPECT_EQ(seqs[i], static_cast<std::uint64_t>(i + 1));
  EXPECT_EQ(peer->WaitForExit(30s), 0);
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(reader.Take()->samples.empty()) << "a command arrived twice";
}

TEST_F(TwoProcessTest, LateJoiningMonitorGetsTheLatestStatus) {
  const Participant participant = Join(1);
  auto peer = StartPeer({"--mode", "status", "--robots", "arm1", "--count", "5"});
  ASSERT_TRUE(peer->WaitForLine("ready", 30s)) << peer->output();
  Reader<handpick_RobotStatus> late(participant, {.robot_id = "arm1"});
  std::vector<handpick_RobotStatus> got;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    const auto taken = late.Take();
    ASSERT_TRUE(taken.ok());
    got.assign(taken->samples.begin(), taken->samples.end());
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_EQ(got.size(), 1u) << "transient-local KEEP_LAST 1 must deliver only the latest";
  EXPECT_EQ(got[0].fruit_count, 5u);
  EXPECT_EQ(CheckWireVersion(got[0]), WireCheck::kMatch);
  peer->CloseStdin();
  EXPECT_EQ(peer->WaitForExit(30s), 0);
}

TEST_F(TwoProcessTest, KilledTargetWriterIsDetectedByLiveliness) {
  const Participant participant = Join(2);
  Reader<handpick_TargetPose> reader(participant, {.robot_id = "arm1"});
  auto peer = StartPeer({"--mode", "targets", "--robots", "arm1", "--rate", "100"});
  ASSERT_TRUE(peer->WaitForLine("ready", 30s)) << peer->output();
  ASSERT_TRUE(WaitForAlive(reader, 1, 20s)) << "the target writer never became alive";
  const auto killed_at = std::chrono::steady_clock::now();
  peer->Signal(SIGKILL);
  ASSERT_TRUE(WaitForAlive(reader, 0, 10s)) << "liveliness loss not reported";
  const auto detected_after = std::chrono::steady_clock::now() - killed_at;
  // The lease is 200 ms; 2 s is a safety bound for a loaded machine, not a measurement.
  EXPECT_LT(detected_after, 2s);
  RecordProperty(
      "liveliness_detection_ms",
      static_cast<int>(
          std::chrono::duration_cast<std::chrono::milliseconds>(detected_after).count()));
}

TEST_F(TwoProcessTest, DeadlineMissesAreReportedWhenTheTargetStreamStops) {
  const Participant participant = Join(3);
  std::atomic<std::uint32_t> missed{0};
  ReaderEvents events;
  events.deadline_missed = [&](const dds_requested_deadline_missed_status_t& s) {
    missed.store(s.total_count);
  };
  Reader<handpick_TargetPose> reader(participant, {.robot_id = "arm1", .events = events});
  auto peer = StartPeer(
      {"--mode", "targets", "--robots", "arm1", "--rate", "100", "--stop-after-ms", "1000"});
  ASSERT_TRUE(peer->WaitForLine("ready", 30s)) << peer->output();
  std::size_t received = 0;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (missed.load() < 3 && std::chrono::steady_clock::now() < deadline) {
    received += reader.Take()->samples.size();
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GT(received, 0u);
  EXPECT_GE(missed.load(), 3u) << "the deadline repeats every 100 ms of silence";
  EXPECT_EQ(reader.Liveliness()->alive_count, 1u) << "a quiet stream is not a dead writer";
  peer->CloseStdin();
  EXPECT_EQ(peer->WaitForExit(30s), 0);
}

TEST_F(TwoProcessTest, TwoRobotsOnOneDomainAreSeparatedByKey) {
  const Participant participant = Join(4);
  Reader<handpick_TargetPose> arm1(participant, {.robot_id = "arm1"});
  Reader<handpick_TargetPose> arm2(participant, {.robot_id = "arm2"});
  Reader<handpick_TargetPose> both(participant, {.max_samples_per_take = 64});
  auto peer = StartPeer({"--mode", "targets", "--robots", "arm1", "arm2", "--rate", "100"});
  ASSERT_TRUE(peer->WaitForLine("ready", 30s)) << peer->output();
  std::map<std::string, int> seen_by_arm1, seen_by_arm2, seen_by_both;
  auto collect = [](Reader<handpick_TargetPose>& r, std::map<std::string, int>& seen) {
    const auto taken = r.Take();  // named: the samples view lives in the Result
    for (const auto& s : taken->samples) ++seen[std::string(TextOf(s.robot_id))];
  };
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline &&
         (seen_by_arm1.empty() || seen_by_arm2.empty() || seen_by_both.size() < 2 ||
          seen_by_arm1.begin()->second < 20 || seen_by_arm2.begin()->second < 20)) {
    collect(arm1, seen_by_arm1);
    collect(arm2, seen_by_arm2);
    collect(both, seen_by_both);
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_EQ(seen_by_arm1.size(), 1u);
  EXPECT_GE(seen_by_arm1["arm1"], 20);
  EXPECT_EQ(seen_by_arm2.size(), 1u);
  EXPECT_GE(seen_by_arm2["arm2"], 20);
  EXPECT_EQ(seen_by_both.size(), 2u);
  peer->CloseStdin();
  EXPECT_EQ(peer->WaitForExit(30s), 0);
}

}  // namespace
}  // namespace handpick::dds
