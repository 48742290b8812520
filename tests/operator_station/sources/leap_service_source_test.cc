// The Leap service's WebSocket source against a test Leap service (a real WebSocket server
// over TCP) serving the shared real recordings: the same frames and targets as the file, at
// the recording's real pace and faster; every state reported as the service comes, goes and
// restarts and its device detaches; malformed and truncated messages skipped; a frame gap
// delivered as "no hand", never as the last frame repeated.
#include "operator_station/sources/leap_service_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "operator_station/sources/recording_source.h"
#include "shared/config/config_loader.h"
#include "shared/hand/hand_pipeline.h"
#include "tests/operator_station/sources/leap_test_data.h"
#include "tests/operator_station/sources/leap_test_service.h"

namespace handpick::sources {
namespace {

using std::chrono::milliseconds;
using testing::LeapTestService;
using testing::ServedFrame;

constexpr auto kStateWait = std::chrono::seconds(5);

// Quick reconnection; a hand gap long enough that a loaded machine's pauses between a test's
// steps are not taken for one (the gap test sets its own).
LeapServiceSourceOptions OptionsFor(std::uint16_t port,
                                    milliseconds hand_gap = milliseconds(1500)) {
  LeapServiceSourceOptions options;
  options.hand_gap = hand_gap;
  options.url.host = "127.0.0.1";
  options.url.port = port;
  options.first_retry_delay = milliseconds(20);
  options.max_retry_delay = milliseconds(200);
  return options;
}

// What the test saw while it called Next().
struct Drained {
  std::vector<hand::HandFrame> frames;
  int losses = 0;  // kDeviceLost returns
};

// Calls Next() until `done(drained)` or `timeout`; true when done.
template <typename Done>
bool DrainUntil(LeapServiceSource& source, std::chrono::milliseconds timeout, Drained* drained,
                Done done) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  hand::HandFrame frame;
  while (!done(*drained)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    const SourceStatus status = source.Next(&frame, milliseconds(20));
    if (status == SourceStatus::kFrame) drained->frames.push_back(frame);
    if (status == SourceStatus::kDeviceLost) ++drained->losses;
  }
  return true;
}

bool WaitForState(LeapServiceSource& source, SourceState state, Drained* drained) {
  return DrainUntil(source, kStateWait, drained,
                    [&](const Drained&) { return source.Health().state == state; });
}

bool WaitForFrames(LeapServiceSource& source, std::size_t count, Drained* drained) {
  return DrainUntil(source, std::chrono::seconds(20), drained,
                    [&](const Drained& d) { return d.frames.size() >= count; });
}

std::vector<hand::HandFrame> ReadFile(const std::filesystem::path& path) {
  RecordingSource file(RecordingSourceOptions{path, HandPreference::kPreferRight, false, false});
  std::vector<hand::HandFrame> frames;
  hand::HandFrame frame;
  while (file.Next(&frame, milliseconds(100)) == SourceStatus::kFrame) frames.push_back(frame);
  return frames;
}

void ExpectSameFrame(const hand::HandFrame& a, const hand::HandFrame& b) {
  EXPECT_EQ(a.frame_id, b.frame_id);
  EXPECT_EQ(a.timestamp_us, b.timestamp_us);
  ASSERT_EQ(a.hand.has_value(), b.hand.has_value()) << "frame " << a.frame_id;
  if (!a.hand) return;
  EXPECT_EQ(a.hand->id, b.hand->id);
  EXPECT_EQ(a.hand->palm_position_mm, b.hand->palm_position_mm) << "frame " << a.frame_id;
  EXPECT_EQ(a.hand->palm_velocity_mm_s, b.hand->palm_velocity_mm_s);
  EXPECT_EQ(a.hand->direction, b.hand->direction);
  EXPECT_EQ(a.hand->visible_time_us, b.hand->visible_time_us);
  EXPECT_EQ(a.hand->pinch_strength, b.hand->pinch_strength);
  for (std::size_t f = 0; f < hand::kFingerCount; ++f) {
    EXPECT_EQ(a.hand->fingers[f].tip_position_mm, b.hand->fingers[f].tip_position_mm);
    EXPECT_EQ(a.hand->fingers[f].extended, b.hand->fingers[f].extended);
  }
}

// The targets of the station's configured pipeline, frame by frame (nullopt: no target).
std::vector<std::optional<Eigen::Vector3d>> TargetsOf(const std::vector<hand::HandFrame>& frames) {
  hand::HandPipeline pipeline(config::LoadOperatorConfig(std::nullopt).hand());
  hand::HandPipelineOutput output;
  std::vector<std::optional<Eigen::Vector3d>> targets;
  for (const hand::HandFrame& frame : frames) {
    pipeline.Process(frame, &output);
    targets.push_back(output.target ? std::optional(output.target->position_m) : std::nullopt);
  }
  return targets;
}

struct ServedRecording {
  const char* name;
  double speed;  // 1: the recording's real pace
};

class LeapServiceSameFramesTest : public ::testing::TestWithParam<ServedRecording> {};

TEST_P(LeapServiceSameFramesTest, DeliversTheFilesFramesAndTheStationAimsAtTheSameTargets) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, GetParam().name);
  const std::vector<ServedFrame> served = LeapTestService::LoadFrames(path);
  LeapTestService service;
  LeapServiceSource source(OptionsFor(service.port()));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  std::size_t sent = 0;
  std::thread streamer([&] { sent = service.Stream(served, GetParam().speed); });
  const bool all = WaitForFrames(source, served.size(), &drained);
  streamer.join();
  ASSERT_TRUE(all) << drained.frames.size() << " of " << served.size() << " frames arrived";
  EXPECT_EQ(sent, served.size());
  EXPECT_EQ(source.Health().frames_skipped, 0u) << source.Health().last_error;
  const std::vector<hand::HandFrame> file = ReadFile(path);
  ASSERT_EQ(drained.frames.size(), file.size());
  for (std::size_t i = 0; i < file.size(); ++i) ExpectSameFrame(drained.frames[i], file[i]);
  EXPECT_EQ(TargetsOf(drained.frames), TargetsOf(file));
  if (GetParam().speed == 1.0) {
    // Released as they arrive: the frames span the recording's own time, not less.
    const double span_us =
        static_cast<double>(served.back().timestamp_us - served.front().timestamp_us);
    const double received_us = static_cast<double>(drained.frames.back().receive_time_us -
                                                   drained.frames.front().receive_time_us);
    EXPECT_GT(received_us, 0.9 * span_us);
    EXPECT_LT(received_us, 3 * span_us + 1e6) << "a loaded machine is late, not this late";
  }
}

INSTANTIATE_TEST_SUITE_P(Recordings, LeapServiceSameFramesTest,
                         ::testing::Values(ServedRecording{"wave", 1.0},
                                           ServedRecording{"rollAndPitchWithEntry", 8.0},
                                           ServedRecording{"Waiting-110fps", 8.0}),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + (info.param.speed == 1.0 ? "_RealPace" : "_SpedUp");
                         });

class LeapServiceSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = testing::LeapDataDir();
    if (!dir) GTEST_SKIP() << "shared Leap recordings not found (set HANDPICK_SOURCE_DIR)";
    frames_ = LeapTestService::LoadFrames(*dir / "wave.ndjson.gz");
  }

  // The first `count` frames of the recording.
  std::vector<ServedFrame> First(std::size_t count) const {
    return {frames_.begin(), frames_.begin() + static_cast<std::ptrdiff_t>(count)};
  }

  std::vector<ServedFrame> frames_;
};

TEST_F(LeapServiceSourceTest, GreetsTheServiceAndReadsItsVersion) {
  LeapTestService service;
  LeapServiceSource source(OptionsFor(service.port()));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  EXPECT_EQ(source.service_version(), LeapTestService::kServiceVersion);
  EXPECT_NE(source.Describe().find(LeapTestService::kServiceVersion), std::string::npos);
  ASSERT_TRUE(DrainUntil(source, kStateWait, &drained,
                         [&](const Drained&) { return service.received().size() >= 3; }));
  EXPECT_EQ(service.received(),
            (std::vector<std::string>{R"({"enableGestures":false})", R"({"background":true})",
                                      R"({"focused":true})"}));
}

TEST_F(LeapServiceSourceTest, ReportsEachStateAsTheServiceAndItsDeviceComeAndGo) {
  LeapTestService service;
  service.Stop();  // the port is known, nobody listens
  LeapServiceSource source(OptionsFor(service.port()));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kServiceLost, &drained));
  EXPECT_FALSE(source.Health().connected);
  EXPECT_NE(source.Health().last_error.find("is the Leap tracking service running"),
            std::string::npos)
      << source.Health().last_error;
  std::this_thread::sleep_for(milliseconds(300));  // several failed attempts: one report
  DrainUntil(source, milliseconds(100), &drained, [](const Drained&) { return false; });
  EXPECT_EQ(drained.losses, 1);

  service.Start();
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  EXPECT_TRUE(source.Health().connected);
  service.Stream(First(40), 0);
  ASSERT_TRUE(WaitForFrames(source, 40, &drained));
  EXPECT_TRUE(drained.frames.back().hand.has_value());

  service.SendDeviceEvent(false, false);
  ASSERT_TRUE(WaitForState(source, SourceState::kDeviceLost, &drained));
  ASSERT_TRUE(WaitForFrames(source, 41, &drained));
  EXPECT_FALSE(drained.frames.back().hand.has_value()) << "a detached device: no hand";
  EXPECT_EQ(drained.losses, 2);
  service.SendDeviceEvent(true, false);
  ASSERT_TRUE(WaitForState(source, SourceState::kWaitingForDevice, &drained));
  service.SendDeviceEvent(true, true);
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));

  service.Stream(First(60), 0);  // the service's clock went on: frames 41–60 are new
  ASSERT_TRUE(WaitForFrames(source, 61, &drained));
  EXPECT_EQ(source.Health().frames_skipped, 40u) << "frames 1–40 again: not after the last";
  service.Stop();
  ASSERT_TRUE(WaitForState(source, SourceState::kServiceLost, &drained));
  ASSERT_TRUE(WaitForFrames(source, 62, &drained));
  EXPECT_FALSE(drained.frames.back().hand.has_value()) << "the service gone: no hand";
  EXPECT_EQ(drained.losses, 3);

  service.Start();  // a restarted service: its clock starts again
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  service.Stream(First(30), 0);
  ASSERT_TRUE(WaitForFrames(source, 92, &drained));
  EXPECT_EQ(service.connections(), 2);
  for (std::size_t i = 1; i < drained.frames.size(); ++i) {
    EXPECT_GT(drained.frames[i].timestamp_us, drained.frames[i - 1].timestamp_us) << i;
  }
}

TEST_F(LeapServiceSourceTest, ReconnectsWhenTheServiceDropsTheConnection) {
  LeapTestService service;
  LeapServiceSource source(OptionsFor(service.port()));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  service.DropClient();
  ASSERT_TRUE(DrainUntil(source, kStateWait, &drained,
                         [&](const Drained&) { return service.connections() == 2; }));
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  EXPECT_EQ(drained.losses, 1);
  service.Stream(First(10), 0);
  EXPECT_TRUE(WaitForFrames(source, 10, &drained));
}

TEST_F(LeapServiceSourceTest, SkipsMalformedAndTruncatedMessagesAndGoesOn) {
  LeapTestService service;
  LeapServiceSource source(OptionsFor(service.port()));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  service.Stream(First(10), 0);
  const std::string& frame = frames_[10].text;
  for (const std::string& bad :
       {std::string("{\"id\":"), frame.substr(0, frame.size() / 2),
        std::string("garbage, not JSON"), std::string(R"({"version":7})"),
        std::string(R"({"event":{"type":"deviceEvent"}})"), std::string(frame.size() * 2, '[')}) {
    service.Send(bad);
  }
  service.Stream({frames_.begin() + 10, frames_.end()}, 0);
  ASSERT_TRUE(WaitForFrames(source, frames_.size(), &drained));
  const SourceHealth health = source.Health();
  EXPECT_EQ(health.frames_skipped, 6u);
  EXPECT_EQ(health.state, SourceState::kStreaming);
  EXPECT_NE(health.last_error.find("Leap service ws://127.0.0.1:"), std::string::npos)
      << health.last_error;
  EXPECT_EQ(drained.frames.size(), frames_.size());
  EXPECT_EQ(drained.frames.back().timestamp_us, frames_.back().timestamp_us);
  EXPECT_EQ(drained.losses, 0) << "the connection stayed up";
}

TEST_F(LeapServiceSourceTest, AFrameGapIsNoHandNeverTheLastFrameRepeated) {
  LeapTestService service;
  LeapServiceSource source(OptionsFor(service.port(), milliseconds(250)));
  Drained drained;
  ASSERT_TRUE(WaitForState(source, SourceState::kStreaming, &drained));
  service.Stream(First(20), 0);
  ASSERT_TRUE(WaitForFrames(source, 20, &drained));
  ASSERT_TRUE(drained.frames.back().hand.has_value());
  const auto silence_from = std::chrono::steady_clock::now();
  ASSERT_TRUE(WaitForFrames(source, 21, &drained));
  const auto gap = std::chrono::steady_clock::now() - silence_from;
  EXPECT_FALSE(drained.frames.back().hand.has_value());
  EXPECT_GT(drained.frames.back().timestamp_us, drained.frames[19].timestamp_us);
  EXPECT_GE(gap, milliseconds(200));
  EXPECT_LT(gap, milliseconds(1500));
  DrainUntil(source, milliseconds(600), &drained, [](const Drained&) { return false; });
  EXPECT_EQ(drained.frames.size(), 21u) << "one no-hand frame per gap, then silence";
  EXPECT_EQ(source.Health().state, SourceState::kStreaming) << "the service is still there";
}

}  // namespace
}  // namespace handpick::sources
