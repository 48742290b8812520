#include "shared/wire/sample_check.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::wire {

void SampleProblem::Set(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(text_, sizeof text_, format, args);
  va_end(args);
}

bool IsPrintableUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x20 || lead == 0x7f) return false;
    if (lead < 0x80) {
      ++i;
      continue;
    }
    // Continuation bytes of a two-, three- or four-byte sequence; overlong forms and values
    // past U+10FFFF are refused by the lead byte's range.
    const std::size_t length = lead >= 0xc2 && lead <= 0xdf   ? 2
                               : lead >= 0xe0 && lead <= 0xef ? 3
                               : lead >= 0xf0 && lead <= 0xf4 ? 4
                                                              : 0;
    if (length == 0 || i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return false;
    }
    const auto second = static_cast<unsigned char>(text[i + 1]);
    if (lead == 0xc2 && second < 0xa0) return false;  // C1 controls
    if (lead == 0xe0 && second < 0xa0) return false;  // overlong
    if (lead == 0xed && second > 0x9f) return false;  // UTF-16 surrogates
    if (lead == 0xf0 && second < 0x90) return false;  // overlong
    if (lead == 0xf4 && second > 0x8f) return false;  // past U+10FFFF
    i += length;
  }
  return true;
}

namespace {

// Generous bounds of what a real arm can report: far outside them a value is garbage, not a
// reading (the servos' own ranges are checked by the robot; this guards the displays).
constexpr double kMaxAngleRad = 64;     // ten turns: a multi-turn wrist twist fits
constexpr double kMaxSpeedRadS = 100;   // servos of this class turn < 10 rad/s
constexpr double kMaxLoadFraction = 2;  // -1 .. 1 of the maximum torque, with margin
constexpr double kMinTemperatureC = -60, kMaxTemperatureC = 200;
constexpr double kMaxVoltageV = 100;
constexpr std::int64_t kHourUs = 3'600'000'000;
constexpr std::int64_t kDayUs = 24 * kHourUs;

// Walks a sample's fields and keeps the first that cannot be believed.
class FieldCheck {
 public:
  explicit FieldCheck(const char* type) : type_(type) {}

  void Number(const char* field, double value, double low, double high) {
    if (problem_) return;
    if (std::isnan(value)) {
      problem_.Set("%s %s is NaN", type_, field);
    } else if (value < low || value > high) {
      problem_.Set("%s %s is %g, outside %g .. %g", type_, field, value, low, high);
    }
  }
  void Integer(const char* field, std::int64_t value, std::int64_t low, std::int64_t high) {
    if (!problem_ && (value < low || value > high)) {
      problem_.Set("%s %s is %lld, outside %lld .. %lld", type_, field,
                   static_cast<long long>(value), static_cast<long long>(low),
                   static_cast<long long>(high));
    }
  }
  // `name` is the value's IDL name, UNKNOWN when this build has none. The field is read as the
  // 32-bit integer it is on the wire: loading a value outside the enum as the enum is undefined.
  template <class E>
  void Enum(const char* field, std::string_view name, const E& value) {
    static_assert(sizeof(E) == sizeof(std::int32_t));
    if (!problem_ && name == kUnknownEnumName) {
      std::int32_t raw = 0;
      std::memcpy(&raw, &value, sizeof raw);
      problem_.Set("%s %s is %d, not a value this program knows", type_, field, raw);
    }
  }
  template <std::size_t N>
  void Text(const char* field, const char (&text)[N]) {
    if (!problem_ && !IsPrintableUtf8(dds::TextOf(text))) {
      problem_.Set("%s %s is not printable UTF-8 text", type_, field);
    }
  }
  // Text of CR LF (or LF) separated lines, each printable UTF-8 (an SDP, a candidate).
  template <std::size_t N>
  void Lines(const char* field, const char (&text)[N]) {
    std::string_view rest = dds::TextOf(text);
    while (!problem_ && !rest.empty()) {
      const std::size_t end = std::min(rest.find('\n'), rest.size());
      std::string_view line = rest.substr(0, end);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (!IsPrintableUtf8(line)) problem_.Set("%s %s is not printable UTF-8 text", type_, field);
      rest.remove_prefix(std::min(end + 1, rest.size()));
    }
  }
  void WireVersion(std::uint32_t received) {
    if (!problem_ && dds::CheckWireVersion(received) != dds::WireCheck::kMatch) {
      problem_.Set("%s has wire version %u, this program speaks %u: update the older side", type_,
                   received, dds::kWireVersion);
    }
  }
  void Servo(const char* group, std::size_t index, const handpick_ServoState& servo) {
    char field[48];
    const auto name = [&](const char* member) {
      std::snprintf(field, sizeof field, "%s[%zu].%s", group, index, member);
      return field;
    };
    Number(name("position_rad"), servo.position_rad, -kMaxAngleRad, kMaxAngleRad);
    Number(name("goal_rad"), servo.goal_rad, -kMaxAngleRad, kMaxAngleRad);
    Number(name("velocity_rad_s"), servo.velocity_rad_s, -kMaxSpeedRadS, kMaxSpeedRadS);
    Number(name("load_fraction"), servo.load_fraction, -kMaxLoadFraction, kMaxLoadFraction);
    Number(name("temperature_c"), servo.temperature_c, kMinTemperatureC, kMaxTemperatureC);
    Number(name("voltage_v"), servo.voltage_v, 0, kMaxVoltageV);
  }

  SampleProblem result() const { return problem_; }

 private:
  const char* type_;
  SampleProblem problem_;
};

}  // namespace

SampleProblem CheckSample(const handpick_JointState& s) {
  FieldCheck check("JointState");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  for (std::size_t i = 0; i < handpick_JOINT_COUNT; ++i) check.Servo("joints", i, s.joints[i]);
  for (std::size_t i = 0; i < handpick_TOOL_COUNT; ++i) check.Servo("tools", i, s.tools[i]);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Integer("applied_target_latency_us", s.applied_target_latency_us, -1, kHourUs);
  check.Integer("latency_uncertainty_us", s.latency_uncertainty_us, 0, kHourUs);
  return check.result();
}

SampleProblem CheckSample(const handpick_RobotStatus& s) {
  FieldCheck check("RobotStatus");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  check.Enum("mode", RobotModeName(s.mode), s.mode);
  check.Enum("harvest_phase", HarvestPhaseName(s.harvest_phase), s.harvest_phase);
  check.Enum("last_fault", FaultCodeName(s.last_fault), s.last_fault);
  check.Enum("operator_link", LinkStateName(s.operator_link), s.operator_link);
  check.Enum("harvest_gesture", GestureKindName(s.harvest_gesture), s.harvest_gesture);
  check.Number("speed_fraction", s.speed_fraction, 0, 1);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Integer("last_pick_duration_us", s.last_pick_duration_us, 0, kDayUs);
  check.Integer("self_check_count", s.self_check_count, 0, handpick_SELF_CHECK_ITEMS_MAX);
  for (std::size_t i = 0; i < handpick_SELF_CHECK_ITEMS_MAX; ++i) {
    check.Text("self_check[].name", s.self_check[i].name);
    check.Text("self_check[].detail", s.self_check[i].detail);
    if (i < s.self_check_count) {
      check.Enum("self_check[].result", SelfCheckResultName(s.self_check[i].result),
                 s.self_check[i].result);
    }
  }
  return check.result();
}

SampleProblem CheckSample(const handpick_HarvestEvent& s) {
  FieldCheck check("HarvestEvent");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  check.Enum("phase", HarvestPhaseName(s.phase), s.phase);
  check.Enum("outcome", HarvestOutcomeName(s.outcome), s.outcome);
  check.Integer("duration_us", s.duration_us, 0, kDayUs);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Text("station_id", s.station_id);
  check.Text("operator_name", s.operator_name);
  check.Text("reason", s.reason);
  return check.result();
}

SampleProblem CheckSample(const handpick_Fault& s) {
  FieldCheck check("Fault");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  check.Enum("code", FaultCodeName(s.code), s.code);
  check.Enum("severity", FaultSeverityName(s.severity), s.severity);
  check.Integer("joint_index", s.joint_index, -1, handpick_JOINT_COUNT + handpick_TOOL_COUNT - 1);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Text("text", s.text);
  return check.result();
}

SampleProblem CheckSample(const handpick_CameraStatus& s) {
  // Generous bounds: far beyond any camera or link, yet no 10^300 bit/s or -5 viewers on a tile.
  constexpr std::int64_t kMaxPixels = 16384;
  constexpr double kMaxFramesPerS = 1000;
  constexpr double kMaxKbps = 10'000'000;
  constexpr std::int64_t kMaxViewers = 10'000;
  FieldCheck check("CameraStatus");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  check.Enum("state", CameraStateName(s.state), s.state);
  check.Integer("width", s.width, 0, kMaxPixels);
  check.Integer("height", s.height, 0, kMaxPixels);
  check.Number("frames_per_s", s.frames_per_s, 0, kMaxFramesPerS);
  check.Number("bitrate_kbps", s.bitrate_kbps, 0, kMaxKbps);
  check.Integer("viewers", s.viewers, 0, kMaxViewers);
  check.Integer("last_frame_age_us", s.last_frame_age_us, -1, INT64_MAX);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Text("source", s.source);
  check.Text("message", s.message);
  return check.result();
}

SampleProblem CheckSample(const handpick_CameraSignal& s) {
  FieldCheck check("CameraSignal");
  check.WireVersion(s.wire_version);
  check.Text("robot_id", s.robot_id);
  check.Enum("kind", CameraSignalKindName(s.kind), s.kind);
  check.Integer("time_us", s.time_us, 0, INT64_MAX);
  check.Lines("text", s.text);
  return check.result();
}

std::uint64_t RefusedSamples::TakeReport(std::int64_t now_us) {
  if (count_ == reported_ || (reported_ != 0 && now_us < next_report_us_)) return 0;
  const std::uint64_t dropped = count_ - reported_;
  reported_ = count_;
  next_report_us_ = now_us + kReportIntervalUs;
  return dropped;
}

std::string RefusedReportText(std::uint64_t dropped, std::string_view from,
                              const SampleProblem& latest) {
  return "dropped " + std::to_string(dropped) + " sample(s) from " + std::string(from) +
         " that cannot be believed (latest: " + std::string(latest.text()) +
         "); check that robot_server runs the same handpick version and look at its log";
}

}  // namespace handpick::wire
