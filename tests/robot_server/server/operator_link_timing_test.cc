#include "robot_server/server/operator_link_timing.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace handpick::robot {
namespace {

constexpr std::int64_t kMs = 1'000;
// The station's monotonic clock is 2 h ahead of the robot's (it booted earlier), the link
// 3 ms each way.
constexpr std::int64_t kStationAhead = 7'200'000 * kMs;
constexpr std::int64_t kOneWay = 3 * kMs;

class OperatorLinkTimingTest : public ::testing::Test {
 protected:
  // The robot publishes a joint state at `robot_send`; the station takes it one way later,
  // and `station_hold` after that sends a target captured `capture_age` before the send,
  // which the robot takes one way later. Returns the robot's receive time.
  std::int64_t Exchange(std::int64_t robot_send, std::int64_t station_hold,
                        std::int64_t capture_age, std::int64_t extra_delay = 0) {
    const std::int64_t station_receive = robot_send + kOneWay + kStationAhead;
    pose_ = {};
    pose_.session_id = session_;
    pose_.send_mono_us = station_receive + station_hold;
    pose_.capture_mono_us = pose_.send_mono_us - capture_age;
    pose_.echo_robot_mono_us = robot_send;
    pose_.echo_receive_mono_us = station_receive;
    return pose_.send_mono_us - kStationAhead + kOneWay + extra_delay;
  }

  OperatorLinkTiming timing_{1'000 * kMs};
  handpick_TargetPose pose_{};
  std::uint64_t session_ = 42;
};

TEST_F(OperatorLinkTimingTest, AgeIsTheTrueAgeOnTheRobotsClockDespiteTheOffset) {
  std::int64_t now = Exchange(2'000 * kMs, 5 * kMs, 8 * kMs);
  EXPECT_EQ(timing_.AgeOf(pose_, now), -1) << "nothing learnt of this session yet";
  EXPECT_TRUE(timing_.Learn(pose_, now));
  now = Exchange(2'020 * kMs, 4 * kMs, 9 * kMs);
  EXPECT_EQ(timing_.AgeOf(pose_, now), 9 * kMs + kOneWay);
  EXPECT_FALSE(timing_.Learn(pose_, now));
}

// Wi-Fi buffering: the same stream, in order, arriving 1.5 s late.
TEST_F(OperatorLinkTimingTest, AHeldTargetShowsItsHoldingTime) {
  std::int64_t now = Exchange(2'000 * kMs, 5 * kMs, 8 * kMs);
  timing_.Learn(pose_, now);
  now = Exchange(2'020 * kMs, 4 * kMs, 9 * kMs, 1'500 * kMs);
  EXPECT_EQ(timing_.AgeOf(pose_, now), 1'500 * kMs + 9 * kMs + kOneWay);
}

TEST_F(OperatorLinkTimingTest, LatencyToTheGoalWriteIsOffsetCorrectedWithItsBound) {
  const std::int64_t now = Exchange(2'000 * kMs, 5 * kMs, 8 * kMs);
  timing_.Learn(pose_, now);
  const auto latency = timing_.HandToGoal(pose_.capture_mono_us, now + 2 * kMs);
  EXPECT_EQ(latency.us, 8 * kMs + kOneWay + 2 * kMs);
  EXPECT_EQ(latency.uncertainty_us, kOneWay);  // half the 6 ms round trip
  EXPECT_EQ(timing_.HandToGoal(0, now).us, -1);
}

TEST_F(OperatorLinkTimingTest, ANewSessionForgetsTheOldStationsClock) {
  std::int64_t now = Exchange(2'000 * kMs, 5 * kMs, 8 * kMs);
  timing_.Learn(pose_, now);
  session_ = 7;
  now = Exchange(2'020 * kMs, 4 * kMs, 9 * kMs);
  EXPECT_EQ(timing_.AgeOf(pose_, now), -1);
  EXPECT_TRUE(timing_.Learn(pose_, now));
  EXPECT_EQ(timing_.HandToGoal(pose_.capture_mono_us, now).us, 12 * kMs);
}

// A station still echoing the joint state of the robot's previous process: no exchange, the
// age falls back to the delay beyond the fastest delivery.
TEST_F(OperatorLinkTimingTest, AnEchoFromBeforeThisProcessStartedIsNoExchange) {
  std::int64_t now = Exchange(500 * kMs, 5 * kMs, 8 * kMs);
  timing_.Learn(pose_, now);
  EXPECT_EQ(timing_.HandToGoal(pose_.capture_mono_us, now).us, -1);
  now = Exchange(520 * kMs, 5 * kMs, 8 * kMs, 200 * kMs);
  EXPECT_EQ(timing_.AgeOf(pose_, now), 200 * kMs + 8 * kMs);
}

TEST_F(OperatorLinkTimingTest, TheEchoCarriesTheNewestTargetAndWhenItCame) {
  const std::int64_t now = Exchange(2'000 * kMs, 5 * kMs, 8 * kMs);
  timing_.Learn(pose_, now);
  handpick_JointState state{};
  timing_.FillEcho(now + 7 * kMs, &state);
  EXPECT_EQ(state.mono_us, now + 7 * kMs);
  EXPECT_EQ(state.echo_station_mono_us, pose_.send_mono_us);
  EXPECT_EQ(state.echo_receive_mono_us, now);
}

}  // namespace
}  // namespace handpick::robot
