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

// Joint j at 30.4 + 5j degrees C and a load of -25 % + 20 % j.
handpick_JointState Joints(const char* robot_id) {
  handpick_JointState js{};
  dds::SetText(js.robot_id, robot_id);
  for (int j = 0; j < handpick_JOINT_COUNT; ++j) {
    js.joints[j].temperature_c = 30.4 + 5 * j;
    js.joints[j].load_fraction = -0.25 + 0.2 * j;
  }
  return js;
}

TEST(StatusBoard, LineShowsEveryColumn) {
  const std::string line = StatusLine(Status("arm7"), std::nullopt, 2'500'000);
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

TEST(StatusBoard, EachJointsTemperatureAndLoadAreShownWaistFirst) {
  RobotStatusBoard board;
  board.Update(Status("arm1"), 0);
  EXPECT_NE(board.LineOf("arm1", 0).find(" -               -               0.0s"),
            std::string::npos)
      << "no joint state yet: " << board.LineOf("arm1", 0);
  EXPECT_FALSE(board.AllHaveJoints());
  handpick_JointState js = Joints("arm1");
  js.joints[3].stale = true;
  EXPECT_TRUE(board.UpdateJoints(js));
  EXPECT_TRUE(board.AllHaveJoints());
  const std::string line = board.LineOf("arm1", 0);
  EXPECT_NE(line.find(" 30/35/40/? "), std::string::npos) << line;
  EXPECT_NE(line.find(" -25/-5/15/? "), std::string::npos) << line;
  const std::string header = StatusHeader();
  EXPECT_EQ(header.find("TEMP_C"), line.find("30/35/40/?")) << header << "\n" << line;
  EXPECT_EQ(header.find("LOAD_%"), line.find("-25/-5/15/?")) << header << "\n" << line;
}

TEST(StatusBoard, ATemperatureChangeCountsALoadChangeDoesNot) {
  RobotStatusBoard board;
  handpick_JointState js = Joints("arm1");
  EXPECT_FALSE(board.UpdateJoints(js));  // no status of that robot yet: nothing shown
  board.Update(Status("arm1"), 0);
  js.joints[1].load_fraction = 0.9;
  EXPECT_FALSE(board.UpdateJoints(js));
  EXPECT_NE(board.LineOf("arm1", 0).find("/90/"), std::string::npos) << board.LineOf("arm1", 0);
  js.joints[1].temperature_c += 0.3;  // 35.4 -> 35.7: shown as 36 instead of 35
  EXPECT_TRUE(board.UpdateJoints(js));
  js.joints[1].temperature_c += 0.1;
  EXPECT_FALSE(board.UpdateJoints(js));
}

TEST(StatusBoard, JsonCarriesTheStatusAgeAndEachJointByName) {
  RobotStatusBoard board;
  board.Update(Status("arm1"), 1'000'000);
  nlohmann::json json = nlohmann::json::parse(board.JsonOf("arm1", 1'500'000));
  EXPECT_EQ(json["robot_id"], "arm1");
  EXPECT_EQ(json["mode"], "MODE_PICKING_READY");
  EXPECT_EQ(json["fruit_count"], 7);
  EXPECT_DOUBLE_EQ(json["age_s"].get<double>(), 0.5);
  EXPECT_TRUE(json["joints"].is_null()) << json;
  board.UpdateJoints(Joints("arm1"));
  json = nlohmann::json::parse(board.JsonOf("arm1", 1'500'000));
  ASSERT_EQ(json["joints"].size(), 4u) << json;
  const char* names[] = {"waist", "shoulder", "elbow", "wrist_pitch"};
  for (int j = 0; j < handpick_JOINT_COUNT; ++j) {
    EXPECT_EQ(json["joints"][j]["name"], names[j]);
    EXPECT_DOUBLE_EQ(json["joints"][j]["temperature_c"].get<double>(), 30.4 + 5 * j);
    EXPECT_DOUBLE_EQ(json["joints"][j]["load_fraction"].get<double>(), -0.25 + 0.2 * j);
    EXPECT_EQ(json["joints"][j]["stale"], false);
  }
  EXPECT_EQ(board.JsonOf("arm9", 0), "");
  EXPECT_EQ(board.RenderJson(1'500'000), board.JsonOf("arm1", 1'500'000) + "\n");
}

TEST(StatusBoard, ANegativeAgeShowsAsZero) {
  const std::string line = StatusLine(Status("arm1"), std::nullopt, -1'000'000);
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
