// Whether a sample from the robot can be believed before anything shows or counts it: every
// number finite and physically possible, every enum one this build knows, every text printable
// UTF-8, the wire version this build speaks. A peer that is faulty, of another version or
// hostile must never crash a station or console, nor put NaN, a 10^300 rad joint or a terminal
// escape sequence in front of the operator. Pure and allocation-free: the station checks every
// joint state it takes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "handpick_camera_signal.h"
#include "handpick_robot.h"

namespace handpick::wire {

// The first reason found, as "JointState joints[2].position_rad is NaN"; empty when believable.
class SampleProblem {
 public:
  explicit operator bool() const { return text_[0] != '\0'; }
  std::string_view text() const { return text_; }
  // printf-style, truncated to fit; used by the checks.
  void Set(const char* format, ...) __attribute__((format(printf, 2, 3)));

 private:
  char text_[128] = {};
};

SampleProblem CheckSample(const handpick_JointState& sample);
SampleProblem CheckSample(const handpick_RobotStatus& sample);
SampleProblem CheckSample(const handpick_HarvestEvent& sample);
SampleProblem CheckSample(const handpick_Fault& sample);
// The camera's health: a known state, sizes, rates and counts a camera can have, printable text.
SampleProblem CheckSample(const handpick_CameraStatus& sample);
// The camera's signalling: a known kind, and text that is printable UTF-8 line by line (an SDP's
// CR LF line ends are allowed, nothing else below U+0020).
SampleProblem CheckSample(const handpick_CameraSignal& sample);

// True when `text` is well-formed UTF-8 without control characters (C0, DEL, C1).
bool IsPrintableUtf8(std::string_view text);

// What a receiver remembers of the samples it refused: how many, and the latest reason, for a
// rate-limited log line and a fault shown to the operator. Allocation-free.
class RefusedSamples {
 public:
  // True (and nothing noted) when `sample` is believable; otherwise notes why at `now_us`.
  template <class T>
  bool Admit(const T& sample, std::int64_t now_us) {
    const SampleProblem problem = CheckSample(sample);
    if (!problem) return true;
    ++count_;
    latest_ = problem;
    latest_us_ = now_us;
    return false;
  }

  std::uint64_t count() const { return count_; }
  const SampleProblem& latest() const { return latest_; }
  std::int64_t latest_us() const { return latest_us_; }  // the receiver's clock; 0: never

  // The refusals not reported yet, when a report is due at `now_us`: the first at once, then
  // at most one report per kReportIntervalUs while they go on (a faulty or hostile peer must
  // not flood a log); 0 when nothing is due.
  static constexpr std::int64_t kReportIntervalUs = 5'000'000;
  std::uint64_t TakeReport(std::int64_t now_us);

 private:
  std::uint64_t count_ = 0;
  SampleProblem latest_;
  std::int64_t latest_us_ = 0;
  std::uint64_t reported_ = 0;
  std::int64_t next_report_us_ = 0;
};

// The log line of a report: "dropped 3 sample(s) from <from> that cannot be believed (latest:
// …); check that robot_server runs the same handpick version and look at its log", with `from`
// as "robot 'arm1'".
std::string RefusedReportText(std::uint64_t dropped, std::string_view from,
                              const SampleProblem& latest);

}  // namespace handpick::wire
