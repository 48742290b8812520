// DDS Security with whole programs over real Cyclone on loopback: an authorized operator drives
// an authorized robot with everything encrypted (checked on the wire with tcpdump, against the
// same run without security), and participants without a valid identity get nothing and move
// nothing. Timing bounds are generous safety limits for a loaded 2-core CI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "tests/support/dds_test_env.h"
#include "tests/security/secure_robot_watch.h"
#include "tests/security/security_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::security_testing {
namespace {

using namespace std::chrono_literals;
using handpick::testing::ChildProcess;
using handpick::testing::TestDomain;
using system_testing::StartRobot;
using system_testing::WithDds;
using ::testing::HasSubstr;

constexpr auto kRobotUp = 30s;
// Strings in the clear unless encrypted: the robot id (key of every topic's samples), the
// injector's station id (in every command) and a topic name (discovery metadata). With security
// the topic names still cross the wire once per handshake, inside the permissions document
// each participant presents (DDS Security sends it unencrypted), so only the plain run checks
// the topic name.
constexpr const char* kRobotMarker = "sec-wire-marker-7e3";
constexpr const char* kStationMarker = "target-injector";
constexpr const char* kTopicMarker = "handpick_operator_command";

std::vector<std::string> Joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::filesystem::path PcapPath(const char* name) {
  return std::filesystem::temp_directory_path() /
         ("handpick-security-" + std::to_string(getpid()) + "-" + name + ".pcap");
}

// sh -c script running "$0" "$@" with stderr into stdout, so a ChildProcess reads both.
constexpr const char* kBothStreams = "exec \"$0\" \"$@\" 2>&1";

bool IsIdle(const handpick_RobotStatus& s) { return s.mode == handpick_MODE_IDLE; }

class SecuritySystemTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string missing = MissingTool("openssl"); !missing.empty())
      GTEST_SKIP() << missing;
  }
  void RequireCapture() {
    if (const std::string missing = MissingTool("tcpdump"); !missing.empty())
      GTEST_SKIP() << missing;
    if (geteuid() != 0) GTEST_SKIP() << "capturing on lo with tcpdump needs root";
  }
};

// One operator session: robot up, the injector brings it to tracking and streams targets; the
// captured wire bytes. `security` empty = plain DDS.
struct Session {
  std::string wire;
  bool tracking = false;
  bool followed = false;
};

Session RunInjectorSession(std::uint32_t domain, const std::filesystem::path& security,
                           bool watch_motion) {
  auto secure = [&](const char* identity) {
    return security.empty() ? std::vector<std::string>{} : SecurityArgs(security, identity);
  };
  LoopbackCapture capture(domain, PcapPath(security.empty() ? "plain" : "secure"));
  Session session;
  {
    std::unique_ptr<SecureRobotWatch> watch;
    dds::DdsFlags watch_flags = security.empty() ? handpick::testing::LoopbackFlags(domain)
                                                 : SecureFlags(domain, security, "monitor");
    watch_flags.robot_id = kRobotMarker;
    if (watch_motion) watch = std::make_unique<SecureRobotWatch>(watch_flags);
    auto robot = StartRobot(
        domain, kRobotMarker,
        Joined({"--config", system_testing::QuickRobotConfigFile().string()}, secure("robot")));
    const std::int64_t start_us = dds::WallClockMicros();
    ChildProcess injector(
        system_testing::TargetInjectorProgram(),
        WithDds(Joined({"--robot-id", kRobotMarker}, secure("operator")), domain));
    session.tracking = injector.WaitForLine("tracking", 60s);
    if (session.tracking && watch_motion) {
      session.followed = injector.WaitForLine("valid", 30s) &&
                         watch->WaitForStatus([](const auto& s) { return s.tracking_on; }, 5s) &&
                         MaxGoalChange(watch->JointStatesSince(start_us)) > 0.05;
    }
    system_testing::Stop(*robot, 15s);
  }
  session.wire = capture.Finish();
  std::filesystem::remove(PcapPath(security.empty() ? "plain" : "secure"));
  return session;
}

TEST_F(SecuritySystemTest, AnAuthorizedOperatorDrivesTheRobotAndNothingReadableIsOnTheWire) {
  RequireCapture();
  const Session session = RunInjectorSession(TestDomain(0), Material().ours, /*watch_motion=*/true);
  ASSERT_TRUE(session.tracking) << "the operator identity could not bring the robot to tracking";
  EXPECT_TRUE(session.followed)
      << "the monitor identity did not see the robot switch tracking on and follow the target";
  ASSERT_GT(session.wire.size(), 20'000u) << "the capture saw almost no DDS traffic";
  EXPECT_EQ(CountOccurrences(session.wire, kRobotMarker), 0u) << "robot id readable on the wire";
  EXPECT_EQ(CountOccurrences(session.wire, kStationMarker), 0u) << "station id readable";
  // The topic name only inside the permissions documents of the handshakes, never in the
  // (encrypted) discovery of readers and writers.
  EXPECT_GT(CountOccurrences(session.wire, kTopicMarker), 0u)
      << "no permissions document in the capture: did the handshakes run?";
  EXPECT_EQ(CountOutsideElement(session.wire, kTopicMarker, "topic"), 0u)
      << "topic name readable outside the permissions documents";
  std::printf("secure session: %zu bytes captured\n", session.wire.size());
}

TEST_F(SecuritySystemTest, WithoutSecurityTheSameSessionIsReadableOnTheWire) {
  RequireCapture();
  const Session session = RunInjectorSession(TestDomain(1), {}, /*watch_motion=*/false);
  ASSERT_TRUE(session.tracking);
  EXPECT_GT(CountOccurrences(session.wire, kRobotMarker), 10u);
  EXPECT_GT(CountOccurrences(session.wire, kStationMarker), 0u);
  EXPECT_GT(CountOccurrences(session.wire, kTopicMarker), 0u);
  std::printf("plain session: %zu bytes captured\n", session.wire.size());
}

// An intruder with `intruder_args` tries for 5 s to command a secure robot; returns its stdout.
struct Intrusion {
  std::string output;     // the intruder's stdout and stderr
  std::string robot_log;  // the robot's stdout and stderr
  std::optional<int> exit_code;
  double goal_change_rad = 0;
  std::size_t joint_states_seen = 0;
  bool robot_stayed_idle = true;
};

Intrusion Intrude(std::uint32_t domain, const std::vector<std::string>& intruder_args) {
  const std::string robot_id = "sec-target-" + std::to_string(domain);
  dds::DdsFlags watch_flags = SecureFlags(domain, Material().ours, "monitor");
  watch_flags.robot_id = robot_id;
  SecureRobotWatch watch(watch_flags);
  // Through sh, so that the robot's log (stderr) is read too.
  ChildProcess robot("/bin/sh",
                     Joined({"-c", kBothStreams, system_testing::RobotServerProgram()},
                            WithDds(Joined({"--robot-id", robot_id, "--log-level", "warn"},
                                           SecurityArgs(Material().ours, "robot")),
                                    domain)));
  Intrusion result;
  if (!watch.WaitForStatus(IsIdle, kRobotUp)) {
    ADD_FAILURE() << "the secure robot never reported idle to the monitor identity";
    return result;
  }
  const std::int64_t since_us = dds::WallClockMicros();
  // Through sh, so that its log (stderr) is read along with its report (stdout).
  ChildProcess intruder(
      "/bin/sh",
      Joined({"-c", kBothStreams, IntruderProgram()},
             WithDds(Joined({"--robot-id", robot_id, "--seconds", "5"}, intruder_args), domain)));
  while (intruder.ReadLine(30s)) {
  }
  result.exit_code = intruder.WaitForExit(10s);
  result.output = intruder.output();
  // Watch for at least 3 s after the intruder started (a refused one ends at once): commands in
  // flight would have acted by then, and the monitor sees dozens of joint states.
  std::this_thread::sleep_until(std::chrono::steady_clock::now() + 500ms);
  while (dds::WallClockMicros() < since_us + 3'000'000) std::this_thread::sleep_for(50ms);
  const auto states = watch.JointStatesSince(since_us);
  result.joint_states_seen = states.size();
  result.goal_change_rad = states.empty() ? 0 : MaxGoalChange(states);
  for (const handpick_RobotStatus& s : watch.StatusesSince(since_us)) {
    result.robot_stayed_idle = result.robot_stayed_idle && IsIdle(s) && s.last_command_seq == 0;
  }
  system_testing::Stop(robot, 15s);
  while (robot.ReadLine(200ms)) {
  }
  result.robot_log = robot.output();
  return result;
}

void ExpectNothingMoved(const Intrusion& intrusion) {
  EXPECT_GT(intrusion.joint_states_seen, 20u) << "the monitor stopped seeing the robot";
  EXPECT_LT(intrusion.goal_change_rad, 1e-9) << "a joint goal changed";
  EXPECT_TRUE(intrusion.robot_stayed_idle) << "the robot left idle or applied a command";
}

TEST_F(SecuritySystemTest, AParticipantWithoutACertificateGetsNothingAndMovesNothing) {
  const Intrusion intrusion = Intrude(TestDomain(2), {});
  EXPECT_EQ(intrusion.exit_code, 0) << intrusion.output;
  EXPECT_THAT(intrusion.output, HasSubstr("received status=0 joints=0 command_readers=0"));

  ExpectNothingMoved(intrusion);
}

TEST_F(SecuritySystemTest, AnotherCasCertificateGetsNothingAndMovesNothing) {
  const Intrusion intrusion = Intrude(TestDomain(3), SecurityArgs(Material().foreign, "operator"));
  EXPECT_EQ(intrusion.exit_code, 0) << intrusion.output;
  EXPECT_THAT(intrusion.output, HasSubstr("received status=0 joints=0 command_readers=0"));
  // The side that answers the handshake (the robot or the intruder, by GUID order) says why.
  EXPECT_THAT(intrusion.output + intrusion.robot_log,
              ::testing::ContainsRegex("\\[dds.security\\] DDS Security refused peer "
                                       "'/O=handpick/CN=[a-z]+': its certificate is not issued by "
                                       "this program's identity CA"))
      << "intruder:\n"
      << intrusion.output << "robot:\n"
      << intrusion.robot_log;
  ExpectNothingMoved(intrusion);
}

TEST_F(SecuritySystemTest, AnotherCasCertificateWithOurTrustFilesIsRefusedWithAClearMessage) {
  const Intrusion intrusion = Intrude(TestDomain(4), SecurityArgs(Material().impostor, "operator"));
  EXPECT_EQ(intrusion.exit_code, 3) << intrusion.output;
  EXPECT_THAT(intrusion.output, HasSubstr("participant refused: cannot create a secure DDS "
                                          "participant as identity 'operator'"));
  EXPECT_THAT(intrusion.output, HasSubstr("is not accepted by identity CA"));
  ExpectNothingMoved(intrusion);
}

TEST_F(SecuritySystemTest, ATamperedGovernanceFileIsRefusedWithAClearMessage) {
  const Intrusion intrusion = Intrude(TestDomain(5), SecurityArgs(Material().tampered, "operator"));
  EXPECT_EQ(intrusion.exit_code, 3) << intrusion.output;
  EXPECT_THAT(intrusion.output, HasSubstr("signed governance"));
  EXPECT_THAT(intrusion.output, HasSubstr("edited after signing"));
  ExpectNothingMoved(intrusion);
}

TEST_F(SecuritySystemTest, TheSameIntruderWithTheOperatorIdentityDoesMoveTheRobot) {
  // Proves the intrusion checks above can fail: the same program, properly authorized.
  const std::uint32_t domain = TestDomain(6);
  const std::string robot_id = "sec-target-" + std::to_string(domain);
  dds::DdsFlags watch_flags = SecureFlags(domain, Material().ours, "monitor");
  watch_flags.robot_id = robot_id;
  SecureRobotWatch watch(watch_flags);
  auto robot = StartRobot(domain, robot_id, SecurityArgs(Material().ours, "robot"));
  ASSERT_TRUE(watch.WaitForStatus(IsIdle, kRobotUp));
  ChildProcess intruder(IntruderProgram(),
                        WithDds(Joined({"--robot-id", robot_id, "--seconds", "5"},
                                       SecurityArgs(Material().ours, "operator")),
                                domain));
  while (intruder.ReadLine(30s)) {
  }
  EXPECT_EQ(intruder.WaitForExit(10s), 0) << intruder.output();
  EXPECT_EQ(intruder.output().find("status=0 "), std::string::npos) << intruder.output();
  EXPECT_TRUE(watch.WaitForStatus(
      [](const handpick_RobotStatus& s) { return s.mode == handpick_MODE_PICKING_READY; }, 5s))
      << "the authorized operator's picking-ready command did not arrive";
  system_testing::Stop(*robot, 15s);
}

}  // namespace
}  // namespace handpick::security_testing
