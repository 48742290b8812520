// The LeapC adapter against the scripted LeapC double, a shared library opened at run time by
// the same loading code as the real libLeapC.so: conversion of tracking events (mm, µs), hand
// choice, no-hand frames, device and service loss, poll failures, lifecycle; and the loader's
// refusals (missing library, a library that is not LeapC).
#include "operator_station/sources/leapc_source.h"

#include <gtest/gtest.h>

#include "operator_station/sources/leapc_library.h"
#include "tests/operator_station/sources/leapc_fake/leapc_fake_control.h"
#include "tests/support/built_program.h"

namespace handpick::sources {
namespace {

constexpr auto kWait = std::chrono::milliseconds(5);

// The double, as the station would find a real one (its control API is linked into this test;
// dlopen of the same file returns the same loaded library).
LeapCSourceOptions FakeOptions(HandPreference preference = HandPreference::kPreferRight) {
  return {preference, testing::BuiltProgram(HANDPICK_LEAPC_FAKE_LIBRARY)};
}

class LeapCSourceTest : public ::testing::Test {
 protected:
  void SetUp() override { leapc_fake::Reset(); }
  LeapCSource source_{FakeOptions()};
  hand::HandFrame frame_;
};

TEST_F(LeapCSourceTest, TrackingEventBecomesAHandFrameInMillimetresAndMicroseconds) {
  LEAP_HAND hand = leapc_fake::MakeHand(7, eLeapHandType_Right, 12.5F, 210.0F, -30.0F);
  hand.palm.velocity = {{100.0F, -50.0F, 25.0F}};
  hand.palm.normal = {{0.0F, -0.8F, 0.6F}};
  hand.visible_time = 1'234'567;
  hand.grab_strength = 0.25F;
  hand.pinch_strength = 0.75F;
  hand.confidence = 0.5F;
  hand.digits[2].is_extended = 0;
  leapc_fake::PushEvent(eLeapEventType_Device);
  leapc_fake::PushTracking(42, 5'000'000'123, {hand});
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame_.frame_id, 42);
  EXPECT_EQ(frame_.timestamp_us, 5'000'000'123);
  ASSERT_TRUE(frame_.hand);
  const hand::HandState& h = *frame_.hand;
  EXPECT_EQ(h.id, 7);
  EXPECT_EQ(h.side, hand::HandSide::kRight);
  EXPECT_DOUBLE_EQ(h.palm_position_mm.x(), 12.5);
  EXPECT_DOUBLE_EQ(h.palm_position_mm.y(), 210.0);
  EXPECT_DOUBLE_EQ(h.palm_velocity_mm_s.z(), 25.0);
  EXPECT_FLOAT_EQ(static_cast<float>(h.palm_normal.y()), -0.8F);
  EXPECT_EQ(h.visible_time_us, 1'234'567);
  EXPECT_DOUBLE_EQ(h.grab_strength, 0.25);
  EXPECT_DOUBLE_EQ(h.pinch_strength, 0.75);
  EXPECT_DOUBLE_EQ(h.confidence, 0.5);
  EXPECT_DOUBLE_EQ(h.finger(hand::Finger::kIndex).tip_position_mm.x(),
                   hand.digits[1].bones[3].next_joint.v[0]);
  EXPECT_TRUE(h.finger(hand::Finger::kIndex).extended);
  EXPECT_FALSE(h.finger(hand::Finger::kMiddle).extended);
  EXPECT_EQ(h.finger(hand::Finger::kIndex).tip_velocity_mm_s, Eigen::Vector3d::Zero());
  const SourceHealth health = source_.Health();
  EXPECT_TRUE(health.connected);
  EXPECT_EQ(health.state, SourceState::kStreaming);
  EXPECT_EQ(health.frames_delivered, 1u);
}

TEST_F(LeapCSourceTest, FingertipVelocityIsDifferencedBetweenFramesOfTheSameHand) {
  LEAP_HAND hand = leapc_fake::MakeHand(3, eLeapHandType_Right, 0, 200, 0);
  leapc_fake::PushTracking(1, 1'000'000, {hand});
  hand.digits[1].bones[3].next_joint.v[1] -= 2.0F;  // index tip 2 mm down in 10 ms
  leapc_fake::PushTracking(2, 1'010'000, {hand});
  hand.id = 4;  // a new hand id: no history, no velocity
  leapc_fake::PushTracking(3, 1'020'000, {hand});
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_NEAR(frame_.hand->finger(hand::Finger::kIndex).tip_velocity_mm_s.y(), -200.0, 1e-3);
  EXPECT_NEAR(frame_.hand->finger(hand::Finger::kThumb).tip_velocity_mm_s.norm(), 0.0, 1e-9);
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame_.hand->finger(hand::Finger::kIndex).tip_velocity_mm_s, Eigen::Vector3d::Zero());
}

TEST_F(LeapCSourceTest, NoHandGivesAnExplicitNoHandFrame) {
  leapc_fake::PushTracking(1, 100, {leapc_fake::MakeHand(1, eLeapHandType_Right, 0, 200, 0)});
  leapc_fake::PushTracking(2, 200, {});
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  ASSERT_TRUE(frame_.hand);
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_FALSE(frame_.hand.has_value());
  EXPECT_EQ(frame_.frame_id, 2);
}

TEST_F(LeapCSourceTest, PrefersTheConfiguredHandAndFallsBackToTheOnlyOne) {
  leapc_fake::PushTracking(1, 100,
                           {leapc_fake::MakeHand(1, eLeapHandType_Left, -50, 200, 0),
                            leapc_fake::MakeHand(2, eLeapHandType_Right, 50, 200, 0)});
  leapc_fake::PushTracking(2, 200, {leapc_fake::MakeHand(1, eLeapHandType_Left, -50, 200, 0)});
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame_.hand->id, 2);
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame_.hand->id, 1);
  EXPECT_EQ(frame_.hand->side, hand::HandSide::kLeft);
}

TEST_F(LeapCSourceTest, NonFinitePalmIsSkippedAndCounted) {
  LEAP_HAND bad = leapc_fake::MakeHand(1, eLeapHandType_Right, 0, 200, 0);
  bad.palm.position.v[0] = std::numeric_limits<float>::quiet_NaN();
  leapc_fake::PushTracking(1, 100, {bad});
  leapc_fake::PushTracking(2, 200, {leapc_fake::MakeHand(1, eLeapHandType_Right, 0, 200, 0)});
  ASSERT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_EQ(frame_.frame_id, 2);
  EXPECT_EQ(source_.Health().frames_skipped, 1u);
  EXPECT_NE(source_.Health().last_error.find("frame 1"), std::string::npos);
}

TEST_F(LeapCSourceTest, DeviceLostIsReportedOnceAndAReturningDeviceStreamsAgain) {
  leapc_fake::PushEvent(eLeapEventType_Device);
  leapc_fake::PushEvent(eLeapEventType_DeviceLost);
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kDeviceLost);
  SourceHealth health = source_.Health();
  EXPECT_FALSE(health.connected);
  EXPECT_EQ(health.state, SourceState::kDeviceLost);
  EXPECT_NE(health.last_error.find("device"), std::string::npos);
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kNoFrame);
  leapc_fake::PushEvent(eLeapEventType_Device);
  leapc_fake::PushTracking(9, 900, {leapc_fake::MakeHand(1, eLeapHandType_Right, 0, 200, 0)});
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kFrame);
  EXPECT_TRUE(source_.Health().connected);
  EXPECT_EQ(source_.Health().state, SourceState::kStreaming);
}

TEST_F(LeapCSourceTest, ServiceConnectionLostIsDeviceLostWithServiceState) {
  leapc_fake::PushEvent(eLeapEventType_Connection);
  leapc_fake::PushEvent(eLeapEventType_ConnectionLost);
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kDeviceLost);
  const SourceHealth health = source_.Health();
  EXPECT_EQ(health.state, SourceState::kServiceLost);
  EXPECT_FALSE(health.connected);
  EXPECT_NE(health.last_error.find("tracking service"), std::string::npos);
  EXPECT_EQ(health.errors, 1u);
}

TEST_F(LeapCSourceTest, ConnectedServiceWithoutDeviceIsWaitingForDevice) {
  leapc_fake::PushEvent(eLeapEventType_Connection);
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kNoFrame);
  EXPECT_EQ(source_.Health().state, SourceState::kWaitingForDevice);
  EXPECT_FALSE(source_.Health().connected);
}

TEST_F(LeapCSourceTest, PollFailureIsAnErrorForGood) {
  leapc_fake::PushPollResult(eLeapRS_UnknownError);
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kError);
  EXPECT_EQ(source_.Health().state, SourceState::kFailed);
  EXPECT_NE(source_.Health().last_error.find("0xE2010000"), std::string::npos);
  leapc_fake::PushTracking(1, 100, {leapc_fake::MakeHand(1, eLeapHandType_Right, 0, 200, 0)});
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kError);
}

TEST_F(LeapCSourceTest, EmptyQueueTimesOutWithNoFrameAndLeavesTheFrameAlone) {
  frame_.frame_id = 77;
  EXPECT_EQ(source_.Next(&frame_, kWait), SourceStatus::kNoFrame);
  EXPECT_EQ(frame_.frame_id, 77);
  EXPECT_GE(leapc_fake::polls(), 1);
}

TEST(LeapCSourceLifecycleTest, OpensOnConstructionAndClosesOnDestruction) {
  leapc_fake::Reset();
  {
    LeapCSource source(FakeOptions());
    EXPECT_EQ(leapc_fake::connections_created(), 1);
    EXPECT_EQ(leapc_fake::connections_opened(), 1);
    EXPECT_EQ(leapc_fake::connections_closed(), 0);
  }
  EXPECT_EQ(leapc_fake::connections_closed(), 1);
  EXPECT_EQ(leapc_fake::connections_destroyed(), 1);
}

TEST(LeapCSourceLifecycleTest, RefusedConnectionThrowsSayingWhatToDo) {
  leapc_fake::Reset(eLeapRS_NotAvailable);
  try {
    LeapCSource source(FakeOptions());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("LeapCreateConnection"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("Ultraleap"), std::string::npos);
  }
}

TEST(LeapCLibraryTest, TheDoubleIsOpenedByPathAndNamedInTheDescription) {
  leapc_fake::Reset();
  LeapCSource source(FakeOptions());
  EXPECT_NE(source.Describe().find(testing::BuiltProgram(HANDPICK_LEAPC_FAKE_LIBRARY)),
            std::string::npos)
      << source.Describe();
}

TEST(LeapCLibraryTest, AMissingLibraryNamesWhatWasTriedAndWhereToGetIt) {
  try {
    LeapCLibrary::Open("/nonexistent/libLeapC.so");
    FAIL() << "expected LeapCLibraryError";
  } catch (const LeapCLibraryError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/libLeapC.so"), std::string::npos) << what;
    EXPECT_NE(what.find("ultraleap-hand-tracking-service"), std::string::npos) << what;
    EXPECT_NE(what.find("hand.source.leapc_library"), std::string::npos) << what;
  }
}

TEST(LeapCLibraryTest, ALibraryThatIsNotLeapCIsRefusedNamingTheMissingFunction) {
  try {
    LeapCLibrary::Open("libz.so.1");  // a library every Debian has, without LeapC's functions
    FAIL() << "expected LeapCLibraryError";
  } catch (const LeapCLibraryError& e) {
    EXPECT_NE(std::string(e.what()).find("has no LeapCreateConnection"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace handpick::sources
