// operator_station's MCAP hand source replays recorded hand frames (and the recorder writes
// what the source reads): positions, absence of the hand, pacing off, loop continuity.
#include "operator_station/sources/mcap_source.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "operator_station/monitor/recording/mcap_recorder.h"
#include "shared/dds/text_field.h"
#include "shared/wire/proto_mirror.h"

namespace handpick::sources {
namespace {

using namespace std::chrono_literals;

// Records `count` hand frames 10 ms apart (every 4th without a hand) for robot "arm1", plus a
// joint state channel the source must ignore, through the real recorder.
std::filesystem::path RecordHandFrames(const std::string& name, int count) {
  const auto path = std::filesystem::path(::testing::TempDir()) / (name + ".mcap");
  recording::McapRecorder recorder(path, {.compression = mcap::Compression::kLz4});
  const telemetry::ChannelSpec& hand_spec = telemetry::SpecOf(wire::TopicId::kHandFrame);
  const telemetry::ChannelSpec& joint_spec = telemetry::SpecOf(wire::TopicId::kJointState);
  const telemetry::JointState joint;
  const std::string joint_bytes = joint.SerializeAsString();
  for (int i = 0; i < count; ++i) {
    handpick_HandFrameSample sample{};
    dds::SetText(sample.robot_id, "arm1");
    sample.frame_id = 100 + i;
    sample.source_time_us = 5'000'000 + i * 10'000;
    sample.hand_present = i % 4 != 3;
    sample.palm_position_mm = {10.0 * i, 200, -5};
    sample.fingertips_mm[1] = {1, 2, 3};
    sample.pinch_strength = 0.5;
    const telemetry::HandFrameSample proto = wire::ToProto(sample);
    const std::string bytes = proto.SerializeAsString();
    const auto log_ns = static_cast<std::int64_t>(i) * 10'000'000;
    EXPECT_EQ(
        recorder.Record({hand_spec, "/arm1/hand_frame", "arm1", log_ns, log_ns, bytes, proto}),
        mcap::WriteStatus::kOk);
    EXPECT_EQ(recorder.Record(
                  {joint_spec, "/arm1/joint_state", "arm1", log_ns, log_ns, joint_bytes, joint}),
              mcap::WriteStatus::kOk);
  }
  EXPECT_EQ(recorder.Close(), mcap::WriteStatus::kOk);
  return path;
}

TEST(McapSource, ReplaysTheRecordedHandFramesInOrder) {
  McapSource source({.path = RecordHandFrames("hand_frames", 8), .realtime = false});
  hand::HandFrame frame;
  for (int i = 0; i < 8; ++i) {
    ASSERT_EQ(source.Next(&frame, 10ms), SourceStatus::kFrame) << i;
    EXPECT_EQ(frame.frame_id, 100 + i);
    EXPECT_EQ(frame.timestamp_us, 5'000'000 + i * 10'000);
    ASSERT_EQ(frame.hand.has_value(), i % 4 != 3) << i;
    if (!frame.hand) continue;
    EXPECT_DOUBLE_EQ(frame.hand->palm_position_mm.x(), 10.0 * i);
    EXPECT_DOUBLE_EQ(frame.hand->fingers[1].tip_position_mm.z(), 3.0);
    EXPECT_DOUBLE_EQ(frame.hand->pinch_strength, 0.5);
    if (i % 4 != 0) {  // a previous frame with a hand exists: 10 mm per 10 ms
      EXPECT_NEAR(frame.hand->palm_velocity_mm_s.x(), 1000.0, 1e-6);
    }
  }
  EXPECT_EQ(source.Next(&frame, 10ms), SourceStatus::kEnd);
  EXPECT_EQ(source.Health().frames_delivered, 8u);
  EXPECT_EQ(source.Health().state, SourceState::kEnded);
}

TEST(McapSource, LoopingContinuesTimesAndIds) {
  McapSource source({.path = RecordHandFrames("hand_loop", 4), .realtime = false, .loop = true});
  hand::HandFrame frame;
  std::int64_t last_time = 0;
  std::int64_t last_id = 0;
  for (int i = 0; i < 12; ++i) {
    ASSERT_EQ(source.Next(&frame, 10ms), SourceStatus::kFrame) << i;
    if (i > 0) {
      EXPECT_GT(frame.timestamp_us, last_time) << i;
      EXPECT_EQ(frame.frame_id, last_id + 1) << i;
    }
    last_time = frame.timestamp_us;
    last_id = frame.frame_id;
  }
}

TEST(McapSource, AFileWithoutHandFramesIsRefusedWithAHint) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "no_hands.mcap";
  { mcap::McapWriter writer(path, {}); }
  try {
    McapSource source({.path = path});
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("handpick-monitor record"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace handpick::sources
