// A robot that sends impossible samples, tried against the real programs: operator_station
// with its console and the read-only dashboard on a test DDS domain, and this test as the
// "robot", publishing every robot-side type with NaN, ±inf, huge, negative, unknown-enum,
// malformed-text and other-version fields, and samples of another robot. The station, the
// dashboard and the monitors (status, stats, log) stay up, both pages show a fault naming what
// was dropped, the arm shown is the last believable one, the monitors say what they dropped, and
// no hostile text reaches a page, a log, a monitor's output or the harvest log.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "shared/dds/participant.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/watched_writer.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"
#include "tests/support/web_test_client.h"

namespace handpick::system_testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kShownPositionRad = 0.4;  // the believable arm the pages must keep showing
// Every hostile text carries this marker: it must never appear on a page or in a log.
constexpr const char* kMarker = "EVIL";

// The robot side of the test: one writer per robot-side topic.
struct FakeRobot {
  explicit FakeRobot(std::uint32_t domain)
      : participant(dds::MakeParticipant(handpick::testing::LoopbackFlags(domain))),
        status(participant),
        joints(participant),
        harvest(participant),
        faults(participant),
        camera(participant) {}

  handpick_RobotStatus Status(const char* robot_id = "arm1") const {
    auto s = dds::MakeSample<handpick_RobotStatus>(robot_id);
    s.time_us = dds::WallClockMicros();
    s.mode = handpick_MODE_PICKING_READY;
    s.speed_fraction = 0.6;
    return s;
  }
  handpick_JointState Joints(const char* robot_id = "arm1") const {
    auto s = dds::MakeSample<handpick_JointState>(robot_id);
    s.time_us = dds::WallClockMicros();
    for (auto& joint : s.joints) joint = {.position_rad = kShownPositionRad, .voltage_v = 12};
    s.applied_target_latency_us = -1;
    return s;
  }
  handpick_HarvestEvent Harvest() const {
    auto s = dds::MakeSample<handpick_HarvestEvent>("arm1");
    s.time_us = dds::WallClockMicros();
    s.phase = handpick_PHASE_CUT;
    s.outcome = handpick_OUTCOME_ABORTED;
    return s;
  }
  handpick_Fault Fault() const {
    auto s = dds::MakeSample<handpick_Fault>("arm1");
    s.time_us = dds::WallClockMicros();
    s.code = handpick_FAULT_SERVO_ERROR;
    s.severity = handpick_SEVERITY_ERROR;
    s.active = true;
    s.joint_index = 1;
    return s;
  }

  // Each kind of impossible value in each type, one sample each.
  void SendHostileSamples() {
    const auto joints_with = [&](auto spoil) {
      auto s = Joints();
      spoil(s);
      (void)this->joints.Write(s);
    };
    joints_with([](auto& s) { s.joints[1].position_rad = kNaN; });
    joints_with([](auto& s) { s.joints[2].goal_rad = kInf; });
    joints_with([](auto& s) { s.joints[0].velocity_rad_s = -kInf; });
    joints_with([](auto& s) { s.joints[3].temperature_c = 1e300; });
    joints_with([](auto& s) { s.tools[0].voltage_v = -48; });
    joints_with([](auto& s) { s.wire_version = dds::kWireVersion + 7; });
    joints_with([](auto& s) { s.applied_target_latency_us = -10'800'000'000; });

    const auto status_with = [&](auto spoil) {
      auto s = Status();
      spoil(s);
      (void)this->status.Write(s);
    };
    status_with([](auto& s) { s.mode = static_cast<handpick_RobotMode>(99); });
    status_with([](auto& s) { s.speed_fraction = kNaN; });
    status_with([](auto& s) { s.self_check_count = 4'000'000'000u; });
    status_with([](auto& s) {
      s.self_check_count = 1;
      dds::SetText(s.self_check[0].name, "EVIL\x1b]0;owned\x07");
    });

    auto event = Harvest();
    dds::SetText(event.reason, "EVIL \xff\xfe not text");
    (void)harvest.Write(event);
    event = Harvest();
    event.duration_us = -5;
    dds::SetText(event.reason, "EVIL negative");
    (void)harvest.Write(event);

    auto fault = Fault();
    dds::SetText(fault.text, "EVIL\x1b[2J\x1b[31mwiped your terminal");
    (void)faults.Write(fault);
    fault = Fault();
    fault.joint_index = 300;
    dds::SetText(fault.text, "EVIL joint 300");
    (void)faults.Write(fault);

    auto lens = dds::MakeSample<handpick_CameraStatus>("arm1");
    lens.state = handpick_CAMERA_STREAMING;
    lens.time_us = dds::WallClockMicros();
    lens.frames_per_s = kNaN;
    (void)camera.Write(lens);
    lens.frames_per_s = 30;
    dds::SetText(lens.message, "EVIL\x1b[2J camera");
    (void)camera.Write(lens);

    // Another robot's samples, impossible or not, are not this station's to show.
    auto other = Joints("arm2");
    other.joints[0].position_rad = kNaN;
    (void)joints.Write(other);
    auto other_fault = Fault();
    dds::SetText(other_fault.robot_id, "arm2");
    dds::SetText(other_fault.text, "EVIL from another robot");
    (void)faults.Write(other_fault);
  }

  dds::Participant participant;
  dds::Writer<handpick_RobotStatus> status;
  dds::WatchedWriter<handpick_JointState> joints;  // as the robot's: monitors read a copy
  dds::Writer<handpick_HarvestEvent> harvest;
  dds::Writer<handpick_Fault> faults;
  dds::Writer<handpick_CameraStatus> camera;
};

// A program whose stderr is merged into the stdout ChildProcess reads, so its log is checked.
std::unique_ptr<ChildProcess> StartWithLog(const std::string& program,
                                           std::vector<std::string> args) {
  args.insert(args.begin(), {"-c", "exec \"$0\" \"$@\" 2>&1", program});
  return std::make_unique<ChildProcess>("/bin/sh", args);
}

// The next state snapshot over `client` that `done` accepts, or nullopt after `timeout`.
template <class Done>
std::optional<json> WaitForState(web::testing::WsTestClient& client, Done done,
                                 std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto text = client.Read(10s);
    if (!text) return std::nullopt;
    EXPECT_EQ(text->find(kMarker), std::string::npos) << "hostile text on the page: " << *text;
    json message = json::parse(*text);  // throws (fails the test) on anything but JSON
    if (message["type"] == "state" && done(message)) return message;
  }
  return std::nullopt;
}

bool ShowsBelievableArm(const json& state) {
  const json& arm = state["joints"]["arm"];
  return arm.size() == 4 && arm[1]["position_rad"].is_number() &&
         std::abs(arm[1]["position_rad"].get<double>() - kShownPositionRad) < 1e-9;
}

std::string DroppedFaultText(const json& state) {
  for (const json& fault : state["faults"]) {
    if (fault["code"] == "INVALID_ROBOT_DATA") return fault["text"].get<std::string>();
  }
  return "";
}

// The robot's status reader of a page can discover the writer after the flood (discovery is
// not symmetric: the writer matched it earlier); the status is transient-local, so the last
// believable one still arrives, then.
bool ShowsBelievableRobot(const json& state) {
  return ShowsBelievableArm(state) && state["robot"]["mode"] == "PICKING_READY";
}

void ExpectPageSurvives(web::testing::WsTestClient& client, const char* page) {
  const auto shown = WaitForState(
      client, [](const json& s) { return ShowsBelievableRobot(s); }, 30s);
  ASSERT_TRUE(shown.has_value()) << page << " never showed the believable arm and status";
  const auto faulted = WaitForState(
      client, [](const json& s) { return !DroppedFaultText(s).empty(); }, 30s);
  ASSERT_TRUE(faulted.has_value()) << page << " never showed the dropped samples";
  const std::string text = DroppedFaultText(*faulted);
  EXPECT_NE(text.find("sample(s) from the robot dropped"), std::string::npos) << text;
  EXPECT_NE(text.find("same handpick version"), std::string::npos) << text;
  EXPECT_TRUE(ShowsBelievableArm(*faulted)) << page << ": " << faulted->dump();
  for (const char* part : {"joints", "robot"}) {
    EXPECT_EQ((*faulted)[part].dump().find("null"), std::string::npos)
        << page << " shows a " << part << " value that is not a number: " << faulted->dump();
  }
  EXPECT_EQ((*faulted)["robot"]["mode"], "PICKING_READY") << (*faulted)["robot"].dump();
}

// A monitor that ran through the flood: it exited cleanly, said it dropped samples (when it
// read from DDS), and printed no hostile text or escape sequence.
void ExpectMonitorDroppedAndShowedNothing(ChildProcess& child, const std::string& what,
                                          std::optional<int> exit_code, bool read_dds = true) {
  while (child.ReadLine(2s)) {
  }  // the rest of its output, to the end
  const std::string out = child.output();
  EXPECT_EQ(exit_code, 0) << "handpick-monitor " << what << ": " << out;
  if (read_dds) EXPECT_NE(out.find("cannot be believed"), std::string::npos) << what << ": " << out;
  EXPECT_EQ(out.find(kMarker), std::string::npos) << what << " shows hostile text: " << out;
  EXPECT_EQ(out.find('\x1b'), std::string::npos) << what << " printed an escape sequence";
}

TEST(HostileRobotSamplesTest, StationConsoleAndDashboardStayUpAndShowWhatWasDropped) {
  const std::uint32_t domain = handpick::testing::TestDomain(0);
  FakeRobot robot(domain);
  ForgetConsoleUrl();
  const int console_port = FreePort();
  auto station =
      StartWithLog(OperatorStationProgram(),
                   WithDds({"--robot-id", "arm1", "--config", NoPickStationConfigFile().string(),
                            "--duration", "200", "--console-port", std::to_string(console_port)},
                           domain));
  const std::string url = WaitForConsoleUrl(30s);
  ASSERT_FALSE(url.empty()) << station->output();
  auto dashboard = StartMonitor(domain, {"dashboard", "--port", "0"});
  const auto dashboard_line = dashboard->ReadLine(30s);
  ASSERT_TRUE(dashboard_line && dashboard_line->rfind("dashboard: http://127.0.0.1:", 0) == 0)
      << dashboard->output();
  const auto dashboard_port =
      static_cast<std::uint16_t>(std::stoi(dashboard_line->substr(dashboard_line->rfind(':') + 1)));
  // The monitors that show, count or keep what the robot says, all for this robot.
  const auto monitor = [&](std::vector<std::string> args) {
    args.insert(args.end(), {"--robot-id", "arm1"});
    return StartWithLog(MonitorProgram(), WithDds(args, domain));
  };
  const auto db = TestDirectory() / "hostile-harvest.db";
  auto status_monitor = monitor({"status"});
  auto stats_monitor = monitor({"stats", "--seconds", "15", "--json"});
  auto log_monitor = monitor({"log", "--db", db.string()});
  // Joint states: station and console (the robot's copy), dashboard, stats and log (the
  // watchers'); statuses: the same but stats, plus status.
  ASSERT_TRUE(robot.joints.peer().WaitForMatched(2, 30s).ok() &&
              robot.joints.watchers().WaitForMatched(3, 30s).ok() &&
              robot.status.WaitForMatched(5, 30s).ok())
      << "station, console, dashboard or a monitor missing";

  web::testing::WsTestClient console(static_cast<std::uint16_t>(console_port),
                                     "/ws?token=" + TokenOf(url));
  web::testing::WsTestClient board(dashboard_port, "/ws");
  // A believable robot first, then every kind of impossible sample, then believable again.
  for (int round = 0; round < 3; ++round) {
    (void)robot.status.Write(robot.Status());
    (void)robot.joints.Write(robot.Joints());
    robot.SendHostileSamples();
    std::this_thread::sleep_for(200ms);
  }
  (void)robot.status.Write(robot.Status());
  (void)robot.joints.Write(robot.Joints());

  ExpectPageSurvives(console, "the console");
  ExpectPageSurvives(board, "the dashboard");
  std::this_thread::sleep_for(1s);  // a status line or two after the flood
  EXPECT_FALSE(station->WaitForExit(0ms).has_value()) << "the station died: " << station->output();
  EXPECT_FALSE(dashboard->WaitForExit(0ms).has_value()) << dashboard->output();
  ASSERT_TRUE(Stop(*station, 15s).has_value());
  EXPECT_EQ(Stop(*dashboard, 10s), 0);
  while (station->ReadLine(2s)) {
  }  // the rest of its output, to the end
  const std::string log = station->output();
  EXPECT_NE(log.find("cannot be believed"), std::string::npos) << log;
  EXPECT_NE(log.find("robot samples dropped"), std::string::npos) << "no count in the status line";
  EXPECT_EQ(log.find(kMarker), std::string::npos) << "hostile text in the station's log: " << log;
  EXPECT_EQ(log.find('\x1b'), std::string::npos) << "an escape sequence reached the terminal";

  ExpectMonitorDroppedAndShowedNothing(*stats_monitor, "stats", stats_monitor->WaitForExit(60s));
  ExpectMonitorDroppedAndShowedNothing(*status_monitor, "status", Stop(*status_monitor, 10s));
  ExpectMonitorDroppedAndShowedNothing(*log_monitor, "log", Stop(*log_monitor, 10s));
  for (const char* table : {"faults", "picks"}) {
    auto reader = StartWithLog(MonitorProgram(), {"log", "--db", db.string(), table, "--json"});
    ExpectMonitorDroppedAndShowedNothing(*reader, table, reader->WaitForExit(30s), false);
  }
}

}  // namespace
}  // namespace handpick::system_testing
