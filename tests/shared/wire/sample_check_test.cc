// Received robot samples are believed only when every field is possible: each kind of hostile
// value in each robot-side type is named by its field, and a real sample passes.
#include "shared/wire/sample_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"

namespace handpick::wire {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

handpick_ServoState PlausibleServo() {
  return {.position_rad = 0.4,
          .velocity_rad_s = -0.2,
          .load_fraction = 0.3,
          .temperature_c = 38,
          .voltage_v = 12.1,
          .goal_rad = 0.41};
}

handpick_JointState PlausibleJointState() {
  auto s = dds::MakeSample<handpick_JointState>("arm1");
  s.time_us = 1'766'000'000'000'000;
  for (auto& joint : s.joints) joint = PlausibleServo();
  for (auto& tool : s.tools) tool = PlausibleServo();
  s.applied_target_latency_us = -1;
  return s;
}

handpick_RobotStatus PlausibleStatus() {
  auto s = dds::MakeSample<handpick_RobotStatus>("arm1");
  s.time_us = 1'766'000'000'000'000;
  s.mode = handpick_MODE_HARVESTING;
  s.speed_fraction = 0.6;
  s.self_check_count = 1;
  dds::SetText(s.self_check[0].name, "joint_2");
  s.self_check[0].result = handpick_CHECK_PASSED;
  dds::SetText(s.self_check[0].detail, "moved 0.05 rad, lag 40 ms — Schulter");
  return s;
}

handpick_HarvestEvent PlausibleHarvestEvent() {
  auto s = dds::MakeSample<handpick_HarvestEvent>("arm1");
  s.phase = handpick_PHASE_CUT;
  s.outcome = handpick_OUTCOME_ABORTED;
  s.duration_us = 1'200'000;
  s.time_us = 5;
  dds::SetText(s.operator_name, "Zoë");
  dds::SetText(s.reason, "gripper lost the fruit");
  return s;
}

handpick_Fault PlausibleFault() {
  auto s = dds::MakeSample<handpick_Fault>("arm1");
  s.code = handpick_FAULT_SERVO_OVER_TEMPERATURE;
  s.severity = handpick_SEVERITY_ERROR;
  s.joint_index = 2;
  dds::SetText(s.text, "elbow at 71 °C: let it cool");
  return s;
}

// The problem `spoil` gives a plausible sample, or "" when it is still believed.
template <class T>
std::string ProblemAfter(T sample, const std::function<void(T&)>& spoil) {
  spoil(sample);
  return std::string(CheckSample(sample).text());
}

TEST(SampleCheck, RealSamplesAreBelieved) {
  EXPECT_FALSE(CheckSample(PlausibleJointState())) << CheckSample(PlausibleJointState()).text();
  EXPECT_FALSE(CheckSample(PlausibleStatus())) << CheckSample(PlausibleStatus()).text();
  EXPECT_FALSE(CheckSample(PlausibleHarvestEvent()));
  EXPECT_FALSE(CheckSample(PlausibleFault()));
}

TEST(SampleCheck, ANonFiniteOrImpossibleJointReadingIsNamed) {
  using S = handpick_JointState;
  const S ok = PlausibleJointState();
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.joints[2].position_rad = kNaN; }),
            "JointState joints[2].position_rad is NaN");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.tools[1].goal_rad = kInf; }),
            "JointState tools[1].goal_rad is inf, outside -64 .. 64");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.joints[0].velocity_rad_s = -kInf; }),
            "JointState joints[0].velocity_rad_s is -inf, outside -100 .. 100");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.joints[3].temperature_c = 1e300; }),
            "JointState joints[3].temperature_c is 1e+300, outside -60 .. 200");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.joints[1].voltage_v = -12; }),
            "JointState joints[1].voltage_v is -12, outside 0 .. 100");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.joints[1].load_fraction = 7; }),
            "JointState joints[1].load_fraction is 7, outside -2 .. 2");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.time_us = -5; }), "");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.applied_target_latency_us = -10'800'000'000; }), "");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.latency_uncertainty_us = -1; }), "");
}

TEST(SampleCheck, AnotherWireVersionIsNamedWithWhatToDo) {
  using S = handpick_JointState;
  const std::string problem =
      ProblemAfter<S>(PlausibleJointState(), [](S& s) { s.wire_version = dds::kWireVersion + 1; });
  EXPECT_NE(problem.find("wire version"), std::string::npos) << problem;
  EXPECT_NE(problem.find("update the older side"), std::string::npos) << problem;
}

TEST(SampleCheck, AStatusWithAnUnknownEnumOrImpossibleFieldIsNamed) {
  using S = handpick_RobotStatus;
  const S ok = PlausibleStatus();
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.mode = static_cast<handpick_RobotMode>(99); }),
            "RobotStatus mode is 99, not a value this program knows");
  EXPECT_NE(
      ProblemAfter<S>(ok, [](S& s) { s.operator_link = static_cast<handpick_LinkState>(-3); }), "");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { s.speed_fraction = kNaN; }),
            "RobotStatus speed_fraction is NaN");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.speed_fraction = 1.5; }), "");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.self_check_count = 4'000'000'000u; }), "");
  EXPECT_NE(ProblemAfter<S>(ok, [](S& s) { s.last_pick_duration_us = -1; }), "");
  EXPECT_EQ(ProblemAfter<S>(ok, [](S& s) { dds::SetText(s.self_check[0].detail, "\x1b[2J"); }),
            "RobotStatus self_check[].detail is not printable UTF-8 text");
  EXPECT_NE(
      ProblemAfter<S>(
          ok, [](S& s) { s.self_check[0].result = static_cast<handpick_SelfCheckResult>(40); }),
      "");
}

TEST(SampleCheck, AnEventWithMalformedTextOrImpossibleDurationIsNamed) {
  using H = handpick_HarvestEvent;
  EXPECT_EQ(
      ProblemAfter<H>(PlausibleHarvestEvent(), [](H& s) { dds::SetText(s.reason, "ok\xff"); }),
      "HarvestEvent reason is not printable UTF-8 text");
  EXPECT_NE(ProblemAfter<H>(PlausibleHarvestEvent(), [](H& s) { s.duration_us = -1; }), "");
  EXPECT_NE(ProblemAfter<H>(PlausibleHarvestEvent(),
                            [](H& s) { s.outcome = static_cast<handpick_HarvestOutcome>(12); }),
            "");
  // A peer that sent no terminator: the whole array is the text, and it is still checked.
  EXPECT_NE(ProblemAfter<H>(PlausibleHarvestEvent(),
                            [](H& s) { std::memset(s.station_id, '\a', sizeof s.station_id); }),
            "");
  using F = handpick_Fault;
  EXPECT_EQ(ProblemAfter<F>(PlausibleFault(), [](F& s) { s.joint_index = 6; }),
            "Fault joint_index is 6, outside -1 .. 5");
  EXPECT_NE(ProblemAfter<F>(PlausibleFault(),
                            [](F& s) { s.severity = static_cast<handpick_FaultSeverity>(9); }),
            "");
  EXPECT_NE(ProblemAfter<F>(PlausibleFault(), [](F& s) { dds::SetText(s.text, "a\nb"); }), "");
}

TEST(SampleCheck, ACameraSignalNeedsAKnownKindAndPrintableLines) {
  using C = handpick_CameraSignal;
  auto offer = dds::MakeSample<C>("arm1");
  offer.from_camera = true;
  offer.kind = handpick_SIGNAL_OFFER;
  dds::SetText(offer.text,
               "v=0\r\no=- 1 0 IN IP4 0.0.0.0\r\ns=-\r\nm=video 9 UDP/TLS/RTP/SAVPF 96\r\n");
  EXPECT_EQ(ProblemAfter<C>(offer, [](C&) {}), "") << "an SDP's CR LF line ends are fine";
  EXPECT_EQ(
      ProblemAfter<C>(offer, [](C& s) { s.kind = static_cast<handpick_CameraSignalKind>(7); }),
      "CameraSignal kind is 7, not a value this program knows");
  EXPECT_EQ(ProblemAfter<C>(offer, [](C& s) { dds::SetText(s.text, "camera gone\x1b[2J"); }),
            "CameraSignal text is not printable UTF-8 text");
  EXPECT_NE(ProblemAfter<C>(offer, [](C& s) { s.wire_version = dds::kWireVersion + 1; }), "");
}

TEST(SampleCheck, ACameraStatusNeedsAKnownStateAndRatesACameraCanHave) {
  using C = handpick_CameraStatus;
  auto status = dds::MakeSample<C>("arm1");
  status.state = handpick_CAMERA_STREAMING;
  status.width = 640;
  status.height = 480;
  status.frames_per_s = 30;
  status.bitrate_kbps = 1800;
  status.viewers = 2;
  status.last_frame_age_us = 33'000;
  status.time_us = 1'700'000'000'000'000;
  dds::SetText(status.source, "/dev/video0");
  EXPECT_EQ(ProblemAfter<C>(status, [](C&) {}), "");
  EXPECT_EQ(ProblemAfter<C>(status, [](C& s) { s.frames_per_s = kNaN; }),
            "CameraStatus frames_per_s is NaN");
  EXPECT_NE(ProblemAfter<C>(status, [](C& s) { s.bitrate_kbps = 1e300; }), "");
  EXPECT_NE(ProblemAfter<C>(status, [](C& s) { s.viewers = 4'000'000'000u; }), "");
  EXPECT_NE(ProblemAfter<C>(status, [](C& s) { s.state = static_cast<handpick_CameraState>(42); }),
            "");
  EXPECT_NE(ProblemAfter<C>(status, [](C& s) { dds::SetText(s.message, "ok\x1b[2J"); }), "");
  EXPECT_EQ(ProblemAfter<C>(status, [](C& s) { s.last_frame_age_us = -1; }), "")
      << "-1 is 'no frame yet'";
}

TEST(SampleCheck, PrintableUtf8RefusesControlsAndMalformedSequences) {
  EXPECT_TRUE(IsPrintableUtf8(""));
  EXPECT_TRUE(IsPrintableUtf8("Grüße, 日本, 🍎"));
  EXPECT_FALSE(IsPrintableUtf8("tab\there"));
  EXPECT_FALSE(IsPrintableUtf8("\x7f"));
  EXPECT_FALSE(
      IsPrintableUtf8("\xc2\x9b"
                      "31m"));                        // C1 control sequence introducer
  EXPECT_FALSE(IsPrintableUtf8("\xc3"));              // truncated
  EXPECT_FALSE(IsPrintableUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsPrintableUtf8("\xe0\x80\xaf"));      // overlong '/'
  EXPECT_FALSE(IsPrintableUtf8("\xed\xa0\x80"));      // a UTF-16 surrogate
  EXPECT_FALSE(IsPrintableUtf8("\xf4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(IsPrintableUtf8("\x80"));              // a lone continuation byte
}

TEST(SampleCheck, RefusedSamplesCountsAndKeepsTheLatestReason) {
  RefusedSamples refused;
  EXPECT_TRUE(refused.Admit(PlausibleFault(), 10));
  auto bad = PlausibleFault();
  bad.joint_index = -7;
  EXPECT_FALSE(refused.Admit(bad, 20));
  auto worse = PlausibleJointState();
  worse.joints[0].position_rad = kNaN;
  EXPECT_FALSE(refused.Admit(worse, 30));
  EXPECT_EQ(refused.count(), 2u);
  EXPECT_EQ(refused.latest().text(), "JointState joints[0].position_rad is NaN");
  EXPECT_EQ(refused.latest_us(), 30);
}

TEST(SampleCheck, RefusalsAreReportedAtOnceThenAtMostEveryFiveSeconds) {
  RefusedSamples refused;
  auto bad = PlausibleFault();
  bad.joint_index = -7;
  EXPECT_EQ(refused.TakeReport(0), 0u) << "nothing refused, nothing to report";
  refused.Admit(bad, 1'000);
  EXPECT_EQ(refused.TakeReport(1'000), 1u) << "the first refusal at once";
  refused.Admit(bad, 2'000);
  refused.Admit(bad, 3'000);
  EXPECT_EQ(refused.TakeReport(3'000), 0u) << "then not before the interval";
  EXPECT_EQ(refused.TakeReport(1'000 + RefusedSamples::kReportIntervalUs), 2u);
  EXPECT_EQ(refused.TakeReport(20'000'000), 0u) << "each refusal is reported once";
  EXPECT_EQ(RefusedReportText(2, "robot 'arm1'", refused.latest()),
            "dropped 2 sample(s) from robot 'arm1' that cannot be believed (latest: Fault "
            "joint_index is -7, outside -1 .. 5); check that robot_server runs the same handpick "
            "version and look at its log");
}

}  // namespace
}  // namespace handpick::wire
