// The DDS layer in one process over real Cyclone on loopback: round trips, robot filtering,
// data-less notices, waitsets, QoS mismatch detection and participant/domain handling.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <numeric>
#include <thread>

#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/support/dds_test_env.h"

namespace handpick::dds {
namespace {

using namespace std::chrono_literals;
using testing::LoopbackFlags;
using testing::TestDomain;

// Takes from `reader` until `wanted` samples were collected or `timeout` passes.
template <class T>
std::vector<T> TakeUntil(Reader<T>& reader, std::size_t wanted, std::chrono::milliseconds timeout,
                         std::size_t* not_alive = nullptr) {
  std::vector<T> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < wanted && std::chrono::steady_clock::now() < deadline) {
    const auto taken = reader.Take();
    EXPECT_TRUE(taken.ok()) << taken.status().ToString();
    got.insert(got.end(), taken->samples.begin(), taken->samples.end());
    if (not_alive != nullptr) *not_alive += taken->not_alive_notices;
    std::this_thread::sleep_for(5ms);
  }
  return got;
}

class DdsLayerTest : public ::testing::Test {
 protected:
  explicit DdsLayerTest(int test_case = 0)
      : participant_(MakeParticipant(LoopbackFlags(TestDomain(test_case)))) {}
  Participant participant_;
};

TEST_F(DdsLayerTest, WrittenSampleIsTakenWithItsContent) {
  Reader<handpick_RobotStatus> reader(participant_);
  Writer<handpick_RobotStatus> writer(participant_);
  ASSERT_TRUE(writer.WaitForMatched(1, 10s)) << "reader never matched";
  auto status = MakeSample<handpick_RobotStatus>("arm1");
  status.fruit_count = 12;
  SetText(status.self_check[0].name, "communication");
  status.self_check[0].result = handpick_CHECK_PASSED;
  status.self_check_count = 1;
  ASSERT_TRUE(writer.Write(status));
  const auto got = TakeUntil(reader, 1, 10s);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].fruit_count, 12u);
  EXPECT_EQ(TextOf(got[0].self_check[0].name), "communication");
  EXPECT_EQ(CheckWireVersion(got[0]), WireCheck::kMatch);
}

TEST_F(DdsLayerTest, RobotFilterKeepsOnlyThatRobotsSamples) {
  Reader<handpick_Fault> arm2(participant_, {.robot_id = "arm2"});
  Reader<handpick_Fault> every(participant_);
  Writer<handpick_Fault> writer(participant_);
  ASSERT_TRUE(writer.WaitForMatched(2, 10s));
  for (const char* robot : {"arm1", "arm2", "arm1", "arm2"}) {
    ASSERT_TRUE(writer.Write(MakeSample<handpick_Fault>(robot)));
  }
  const auto all = TakeUntil(every, 4, 10s);
  EXPECT_EQ(all.size(), 4u);
  const auto only = TakeUntil(arm2, 2, 10s);
  ASSERT_EQ(only.size(), 2u);
  for (const auto& f : only) EXPECT_EQ(TextOf(f.robot_id), "arm2");
}

TEST_F(DdsLayerTest, ReaderRejectsTooLongRobotId) {
  EXPECT_THROW(Reader<handpick_Fault>(participant_, {.robot_id = std::string(40, 'x')}), DdsError);
}

TEST_F(DdsLayerTest, WriterGoingAwayGivesANoticeWithoutData) {
  Reader<handpick_Fault> reader(participant_);
  auto writer = std::make_unique<Writer<handpick_Fault>>(participant_);
  ASSERT_TRUE(writer->WaitForMatched(1, 10s));
  ASSERT_TRUE(writer->Write(MakeSample<handpick_Fault>("arm1")));
  ASSERT_EQ(TakeUntil(reader, 1, 10s).size(), 1u);
  writer.reset();
  std::size_t not_alive = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (not_alive == 0 && std::chrono::steady_clock::now() < deadline) {
    EXPECT_TRUE(TakeUntil(reader, 1, 100ms, &not_alive).empty()) << "no data expected";
  }
  EXPECT_GE(not_alive, 1u);
}

TEST_F(DdsLayerTest, WaitSetWakesForDataAndGuardAndTimesOut) {
  Reader<handpick_GestureEvent> reader(participant_);
  Writer<handpick_GestureEvent> writer(participant_);
  GuardCondition guard(participant_);
  WaitSet waitset(participant_);
  waitset.AttachData(reader.handle(), 1);
  waitset.AttachGuard(guard, 2);
  const auto idle = waitset.Wait(20ms);
  ASSERT_TRUE(idle.ok());
  EXPECT_TRUE(idle->empty());
  ASSERT_TRUE(guard.Trigger());
  const auto woken = waitset.Wait(5s);
  ASSERT_TRUE(woken.ok());
  EXPECT_THAT(*woken, ::testing::ElementsAre(2));
  ASSERT_TRUE(guard.Reset());
  ASSERT_TRUE(writer.WaitForMatched(1, 10s));
  ASSERT_TRUE(writer.Write(MakeSample<handpick_GestureEvent>("arm1")));
  const auto data = waitset.Wait(10s);
  ASSERT_TRUE(data.ok());
  EXPECT_THAT(*data, ::testing::ElementsAre(1));
  EXPECT_EQ(reader.Take()->samples.size(), 1u);
}

TEST_F(DdsLayerTest, WriterWithoutDeadlineDoesNotMatchATargetReader) {
  std::atomic<int> incompatible{0};
  ReaderEvents events;
  events.incompatible_qos = [&](const dds_requested_incompatible_qos_status_t&) {
    incompatible.fetch_add(1);
  };
  Reader<handpick_TargetPose> reader(participant_, {.events = events});
  Qos no_deadline;
  no_deadline.BestEffort().KeepLast(1);
  Writer<handpick_TargetPose> writer(participant_, {.qos = no_deadline});
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (incompatible.load() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(incompatible.load(), 1);
  EXPECT_EQ(reader.Matched()->current_count, 0u);
  EXPECT_EQ(reader.IncompatibleQos()->last_policy_id, DDS_DEADLINE_QOS_POLICY_ID);
}

TEST_F(DdsLayerTest, DeadlineMissIsReportedThroughTheListener) {
  std::atomic<std::uint32_t> missed{0};
  ReaderEvents events;
  events.deadline_missed = [&](const dds_requested_deadline_missed_status_t& s) {
    missed.store(s.total_count);
  };
  RoleTiming timing;
  timing.target_deadline = 50ms;
  const Qos qos = QosFor(Role::kTarget, timing);
  Reader<handpick_TargetPose> reader(participant_, {.qos = qos, .events = events});
  Writer<handpick_TargetPose> writer(participant_, {.qos = qos});
  ASSERT_TRUE(writer.WaitForMatched(1, 10s));
  ASSERT_TRUE(writer.Write(MakeSample<handpick_TargetPose>("arm1")));
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (missed.load() < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_GE(missed.load(), 2u);
}

// A reader deep enough to keep a burst of joint states: the peer's or the watchers'.
ReaderOptions JointStates(bool watcher) {
  Qos qos = watcher ? QosForWatcher(Role::kTelemetry) : QosFor(Role::kTelemetry);
  qos.KeepLast(256);
  return {.max_samples_per_take = 256, .qos = qos};
}

std::vector<std::uint64_t> Seqs(const std::vector<handpick_JointState>& samples) {
  std::vector<std::uint64_t> seqs;
  for (const auto& s : samples) seqs.push_back(s.seq);
  return seqs;
}

std::vector<std::uint64_t> OneTo(std::uint64_t n) {
  std::vector<std::uint64_t> seqs(n);
  std::iota(seqs.begin(), seqs.end(), 1);
  return seqs;
}

TEST_F(DdsLayerTest, AWatchedStreamGivesThePeerAndTheWatchersOneCopyEach) {
  Reader<handpick_JointState> peer(participant_, JointStates(false));
  Reader<handpick_JointState> watcher(participant_, JointStates(true));
  WatchedWriter<handpick_JointState> writer(participant_);
  ASSERT_TRUE(writer.peer().WaitForMatched(1, 10s));
  auto sample = MakeSample<handpick_JointState>("arm1");
  for (std::uint64_t seq = 1; seq <= 20; ++seq) {
    sample.seq = seq;
    ASSERT_TRUE(writer.Write(sample));
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(Seqs(TakeUntil(peer, 20, 10s)), OneTo(20));
  EXPECT_EQ(Seqs(TakeUntil(watcher, 20, 10s)), OneTo(20)) << "in order, each once";
  EXPECT_TRUE(TakeUntil(peer, 1, 200ms).empty()) << "the watchers' copy reached the peer";
  EXPECT_EQ(writer.watcher_copies_dropped(), 0u);
  EXPECT_EQ(writer.watcher_copies_failed(), 0u);
}

// Holds the relay thread until released: a relay that has fallen behind.
std::atomic<bool> relay_released{false};
void HoldTheRelay() {
  while (!relay_released.load()) std::this_thread::sleep_for(1ms);
}

TEST_F(DdsLayerTest, AWatcherRelayBehindDropsTheWatchersCopyNeverThePeers) {
  using Watched = WatchedWriter<handpick_JointState>;
  Reader<handpick_JointState> peer(participant_, JointStates(false));
  Reader<handpick_JointState> watcher(participant_, JointStates(true));
  relay_released = false;
  Watched writer(participant_, HoldTheRelay);
  ASSERT_TRUE(writer.peer().WaitForMatched(1, 10s));
  constexpr std::uint64_t kWritten = Watched::kQueueDepth + 10;
  auto sample = MakeSample<handpick_JointState>("arm1");
  for (std::uint64_t seq = 1; seq <= kWritten; ++seq) {
    sample.seq = seq;
    ASSERT_TRUE(writer.Write(sample)) << "the peer's copy must not wait for the watchers";
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(writer.watcher_copies_dropped(), 10u);
  EXPECT_EQ(Seqs(TakeUntil(peer, kWritten, 10s)), OneTo(kWritten));
  relay_released = true;
  EXPECT_EQ(Seqs(TakeUntil(watcher, Watched::kQueueDepth, 10s)), OneTo(Watched::kQueueDepth))
      << "the queued copies, oldest first; the newest were dropped";
}

TEST(ParticipantTest, ParticipantsShareOneConfiguredDomain) {
  const auto flags = LoopbackFlags(TestDomain(1));
  Participant first = MakeParticipant(flags);
  Participant second = MakeParticipant(flags);
  EXPECT_NE(first.handle(), second.handle());
  ParticipantOptions other = ToParticipantOptions(flags);
  other.config +=
      ",<CycloneDDS><Domain><General><MaxMessageSize>1400B</MaxMessageSize>"
      "</General></Domain></CycloneDDS>";
  EXPECT_THROW(Participant{other}, DdsError);
}

TEST(ParticipantTest, BrokenProfileFailsWithAClearMessage) {
  ParticipantOptions options;
  options.domain_id = TestDomain(2);
  options.config = "<CycloneDDS><Domain><General><NoSuchElement/></General></Domain></CycloneDDS>";
  try {
    Participant participant(options);
    FAIL() << "a broken profile was accepted";
  } catch (const DdsError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot create DDS domain"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--dds-profile"));
  }
}

}  // namespace
}  // namespace handpick::dds
