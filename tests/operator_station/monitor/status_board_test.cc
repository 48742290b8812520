#include "operator_station/monitor/status_board.h"

#include <gtest/gtest.h>

#include "shared/dds/text_field.h"

namespace handpick::monitor {
namespace {

handpick_RobotStatus Status(const char* robot_id) {
  handpick_RobotStatus s{};
  dds::SetText(s.robot_id, robot_id);
  s.mode = handpick_MODE_PICKING_READY;
  s.harvest_phase = handpick_PHASE_GRIP;
  s.tracking_on = true;
  s.operator_link = handpick_LINK_OK;
  s.fruit_count = 7;
  s.last_pick_duration_us = 4'250'000;
  s.speed_fraction = 0.5;
  s.last_fault = handpick_FAULT_BAD_TARGET;
  s.time_us = 1'000'000;
  s.seq = 1;
  return s;
}

TEST(StatusBoard, LineShowsEveryColumn) {
  const std::string line = StatusLine(Status("arm7"), 2'500'000);
  for (const char* part : {"arm7", "picking_ready", "grip", " on ", " ok ", " 7 ", "4.2s", "50%",
                           "bad_target", "2.5s"}) {
    EXPECT_NE(line.find(part), std::string::npos) << "'" << part << "' missing in: " << line;
  }
  EXPECT_EQ(StatusHeader().rfind("ROBOT", 0), 0u);
}

TEST(StatusBoard, LatchesAndEmptyValuesAreReadable) {
  handpick_RobotStatus s = Status("arm1");
  s.estop_latched = true;
  s.rearm_required = true;
  s.last_fault = handpick_FAULT_NONE;
  s.last_pick_duration_us = 0;
  const std::string line = StatusFields(s);
  EXPECT_NE(line.find("estop+rearm"), std::string::npos) << line;
  EXPECT_EQ(line.find("none"), std::string::npos) << line;
  EXPECT_NE(StatusFields(Status("arm1")).find(" - "), std::string::npos);  // no latch
}

TEST(StatusBoard, ANegativeAgeShowsAsZero) {
  const std::string line = StatusLine(Status("arm1"), -1'000'000);
  EXPECT_EQ(line.substr(line.size() - 5), " 0.0s") << line;
}

TEST(StatusBoard, OnlyShownChangesCount) {
  RobotStatusBoard board;
  handpick_RobotStatus s = Status("arm1");
  EXPECT_TRUE(board.Update(s, 10));  // new robot
  s.seq = 2;
  s.time_us += 1'000'000;
  EXPECT_FALSE(board.Update(s, 20));  // the periodic repeat
  s.fruit_count = 8;
  EXPECT_TRUE(board.Update(s, 30));
  s.mode = handpick_MODE_SAFE_STOP;
  EXPECT_TRUE(board.Update(s, 40));
  EXPECT_EQ(board.size(), 1u);
  EXPECT_NE(board.LineOf("arm1", s.time_us).find("safe_stop"), std::string::npos);
  EXPECT_EQ(board.LineOf("arm9", s.time_us), "");
}

// The age counts on this machine's clock from when the status was taken: a robot whose wall
// clock is 3 h behind still shows a fresh status as fresh.
TEST(StatusBoard, TheAgeCountsFromReceiptNotFromTheRobotsWallClock) {
  RobotStatusBoard board;
  handpick_RobotStatus s = Status("arm1");
  s.time_us -= 10'800'000'000;
  board.Update(s, 5'000'000);
  const std::string line = board.LineOf("arm1", 5'300'000);
  EXPECT_EQ(line.substr(line.size() - 5), " 0.3s") << line;
}

TEST(StatusBoard, RendersRobotsSortedWithAHeader) {
  RobotStatusBoard board;
  board.Update(Status("zeta"), 0);
  board.Update(Status("alpha"), 0);
  EXPECT_TRUE(board.Has("zeta"));
  EXPECT_FALSE(board.Has("beta"));
  EXPECT_EQ(board.RobotIds(), (std::vector<std::string>{"alpha", "zeta"}));
  const std::string text = board.Render(2'000'000);
  const auto header = text.find("ROBOT");
  const auto alpha = text.find("alpha");
  const auto zeta = text.find("zeta");
  EXPECT_EQ(header, 0u);
  EXPECT_LT(alpha, zeta);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}

}  // namespace
}  // namespace handpick::monitor
