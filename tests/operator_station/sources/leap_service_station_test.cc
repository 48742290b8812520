// operator_station with --source ws://... against the test Leap service (in this process):
// it waits for a service that is not up yet, tracks the served recording, rides out a dropped
// connection and a service restart, never crashes, and processes every served hand frame
// exactly once (and one no-hand frame per gap).
#include <gtest/gtest.h>

#include <thread>

#include "tests/operator_station/sources/leap_test_data.h"
#include "tests/operator_station/sources/leap_test_service.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::sources {
namespace {

using namespace std::chrono_literals;
using testing::LeapTestService;

TEST(LeapServiceStationTest, TracksThroughADroppedConnectionAndAServiceRestart) {
  HANDPICK_LEAP_RECORDING_OR_SKIP(path, "wave");
  const auto frames = LeapTestService::LoadFrames(path);
  LeapTestService service;
  service.Stop();  // the station starts first: it must not inherit the listening socket
  auto station = system_testing::StartStation(
      handpick::testing::TestDomain(0), "leap-ws",
      {"--source", service.url(), "--duration", "10", "--json", "--console-port", "0"});
  std::this_thread::sleep_for(300ms);  // it finds no service, and retries
  service.Start();
  ASSERT_TRUE(service.WaitForConnections(1, 20s)) << "the station never connected";
  std::this_thread::sleep_for(500ms);  // the source connects before the station runs its loop
  EXPECT_EQ(service.Stream(frames, 2.0), frames.size());
  std::this_thread::sleep_for(300ms);
  service.DropClient();
  ASSERT_TRUE(service.WaitForConnections(2, 5s)) << "no reconnection after a dropped connection";
  service.Stop();
  std::this_thread::sleep_for(500ms);
  service.Start();
  ASSERT_TRUE(service.WaitForConnections(3, 10s)) << "no reconnection after the restart";
  EXPECT_EQ(service.Stream(frames, 2.0), frames.size());
  const auto summary = system_testing::ReadJsonLine(*station, 60s);
  ASSERT_TRUE(summary) << "no session summary: " << station->output();
  EXPECT_EQ(station->WaitForExit(30s), 0);
  EXPECT_EQ((*summary)["hand_frames"], 2 * frames.size()) << summary->dump();
  EXPECT_GE((*summary)["frames"], 2 * frames.size() + 1) << "a no-hand frame after each gap";
}

}  // namespace
}  // namespace handpick::sources
