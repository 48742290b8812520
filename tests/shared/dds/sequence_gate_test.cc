#include "shared/dds/sequence_gate.h"

#include <gtest/gtest.h>

#include "handpick.h"

namespace handpick::dds {
namespace {

constexpr std::uint64_t kSession = 1'700'000'000'000'000;

TEST(SequenceGateTest, AcceptsConsecutiveSequenceNumbersOnce) {
  SequenceGate gate;
  for (std::uint64_t seq = 1; seq <= 5; ++seq) {
    EXPECT_EQ(gate.Admit("station", kSession, seq).verdict, GateVerdict::kAccepted) << seq;
  }
}

TEST(SequenceGateTest, RejectsDuplicateAndStale) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("station", kSession, 1).accepted());
  ASSERT_TRUE(gate.Admit("station", kSession, 2).accepted());
  EXPECT_EQ(gate.Admit("station", kSession, 2).verdict, GateVerdict::kDuplicate);
  EXPECT_EQ(gate.Admit("station", kSession, 1).verdict, GateVerdict::kStale);
  EXPECT_EQ(gate.Admit("station", kSession, 3).verdict, GateVerdict::kAccepted);
}

TEST(SequenceGateTest, ReportsGapsAndStillAccepts) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("station", kSession, 1).accepted());
  const GateDecision d = gate.Admit("station", kSession, 5);
  EXPECT_EQ(d.verdict, GateVerdict::kAcceptedAfterGap);
  EXPECT_EQ(d.missed, 3u);
  EXPECT_EQ(gate.Admit("station", kSession, 4).verdict, GateVerdict::kStale);
}

TEST(SequenceGateTest, FirstSampleOfAStationMidSessionCountsTheGap) {
  SequenceGate gate;
  const GateDecision d = gate.Admit("station", kSession, 10);
  EXPECT_EQ(d.verdict, GateVerdict::kAcceptedAfterGap);
  EXPECT_EQ(d.missed, 9u);
}

TEST(SequenceGateTest, SequenceZeroIsNeverAccepted) {
  SequenceGate gate;
  EXPECT_EQ(gate.Admit("station", kSession, 0).verdict, GateVerdict::kDuplicate);
}

TEST(SequenceGateTest, NewerSessionRestartsTheSequence) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("station", kSession, 1).accepted());
  ASSERT_TRUE(gate.Admit("station", kSession, 2).accepted());
  EXPECT_EQ(gate.Admit("station", kSession + 1, 1).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(gate.Admit("station", kSession, 3).verdict, GateVerdict::kOldSession);
}

// Session ids are random: a restarted station may well draw a smaller one, and the robot must
// follow it; the session it replaced stays refused.
TEST(SequenceGateTest, ASmallerNewSessionIdIsANewSessionAndTheReplacedOneStaysRefused) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("station", kSession, 7).accepted());
  EXPECT_EQ(gate.Admit("station", 42, 1).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(gate.Admit("station", kSession, 8).verdict, GateVerdict::kOldSession);
  EXPECT_EQ(gate.Admit("station", 42, 2).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(gate.Admit("station", kSession + 5, 1).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(gate.Admit("station", 42, 3).verdict, GateVerdict::kOldSession);
}

TEST(SequenceGateTest, StationsAreIndependent) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("left", kSession, 1).accepted());
  EXPECT_EQ(gate.Admit("right", kSession, 1).verdict, GateVerdict::kAccepted);
  EXPECT_EQ(gate.Admit("left", kSession, 1).verdict, GateVerdict::kDuplicate);
}

TEST(SequenceGateTest, EvictsTheLeastRecentlyAdmittedStationWhenFull) {
  SequenceGate gate(2);
  ASSERT_TRUE(gate.Admit("a", kSession, 1).accepted());
  ASSERT_TRUE(gate.Admit("b", kSession, 1).accepted());
  ASSERT_TRUE(gate.Admit("a", kSession, 2).accepted());                      // b is now the oldest
  ASSERT_TRUE(gate.Admit("c", kSession, 1).accepted());                      // evicts b
  EXPECT_EQ(gate.Admit("a", kSession, 2).verdict, GateVerdict::kDuplicate);  // a kept
  EXPECT_EQ(gate.Admit("b", kSession, 1).verdict, GateVerdict::kAccepted);   // b forgotten
}

TEST(SequenceGateTest, ClearForgetsEveryStation) {
  SequenceGate gate;
  ASSERT_TRUE(gate.Admit("station", kSession, 1).accepted());
  gate.Clear();
  EXPECT_EQ(gate.Admit("station", kSession, 1).verdict, GateVerdict::kAccepted);
}

TEST(SequenceGateTest, AdmitsWireSamplesByStationSessionAndSeq) {
  SequenceGate gate;
  handpick_OperatorCommand command{};
  SetText(command.station_id, "laptop");
  command.session_id = kSession;
  command.seq = 1;
  EXPECT_TRUE(gate.Admit(command).accepted());
  EXPECT_FALSE(gate.Admit(command).accepted());
  EXPECT_EQ(gate.Admit("laptop", kSession, 1).verdict, GateVerdict::kDuplicate);
}

TEST(SequenceGateTest, VerdictNamesAreReadable) {
  EXPECT_STREQ(GateVerdictName(GateVerdict::kDuplicate), "duplicate");
  EXPECT_STREQ(GateVerdictName(GateVerdict::kOldSession), "old session");
}

}  // namespace
}  // namespace handpick::dds
