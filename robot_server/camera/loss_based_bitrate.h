// Congestion control for the camera's one shared H.264 encoder, from what the viewers' browsers
// report in their RTCP receiver reports (webrtcbin's "remote-inbound-rtp" statistics).
//
// Per viewer, a loss-based rate controller in the manner of WebRTC's loss-based estimate
// (Google Congestion Control's sender side): a report with more than 10 % of its packets lost
// lowers the rate to rate × (1 − loss / 2); 2 to 10 % holds it; below 2 % the rate grows by
// 8 % per second since the last report. Always within [min_kbps, max_kbps].
//
// The encoder is shared (one x264 encode on the robot's 2 cores, whatever the number of
// pages), so its bitrate is the lowest of the viewers' rates: a lossy viewer lowers the
// picture for all of them, and the others keep their frames instead of losing them too.
// Pure: the caller supplies the reports and the clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace handpick::camera {

// One RTCP receiver report block, as webrtcbin's statistics give it.
struct ReceiverReport {
  double fraction_lost = 0;       // 0..1 of the packets since the viewer's previous report
  double jitter_s = 0;            // interarrival jitter, seconds
  std::int64_t packets_lost = 0;  // cumulative
  double round_trip_s = 0;        // 0 when not known yet
};

struct BitrateLimits {
  int min_kbps = 300;
  int max_kbps = 1500;
};

// Above this share of lost packets a report lowers the rate; below kIncreaseBelow it raises it.
inline constexpr double kDecreaseAbove = 0.10;
inline constexpr double kIncreaseBelow = 0.02;
// Growth per second of a loss-free link.
inline constexpr double kIncreasePerSecond = 0.08;

class LossBasedBitrate {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts at max_kbps (the configured bitrate): a LAN viewer sees full quality at once.
  explicit LossBasedBitrate(BitrateLimits limits);

  // A new receiver report arrived at `now`; returns the new rate, kbit/s.
  int OnReport(const ReceiverReport& report, Clock::time_point now);
  int kbps() const { return static_cast<int>(rate_kbps_); }

 private:
  BitrateLimits limits_;
  double rate_kbps_;
  std::optional<Clock::time_point> last_report_;
};

// One viewer's newest report; `sequence` counts the distinct reports received so far (a
// repeat of the same number is not a new report).
struct ViewerReport {
  std::uint64_t viewer_id = 0;
  std::uint64_t sequence = 0;
  ReceiverReport report;
};

// A viewer with no new report for this long no longer holds the others' rate down (a page
// gone silent whose connection has not failed yet).
inline constexpr std::chrono::seconds kSilentViewerAfter{5};

// The shared encoder's rate: one LossBasedBitrate per viewer, the lowest of them.
class SharedEncoderBitrate {
 public:
  explicit SharedEncoderBitrate(BitrateLimits limits) : limits_(limits) {}

  // The viewers connected now with their newest reports (viewers missing from `viewers` are
  // forgotten); returns the encoder's rate: the lowest rate among the viewers that reported
  // within kSilentViewerAfter, the rate of before when all are silent (a cut link: nothing
  // tells which way to go), max_kbps with no viewer.
  int Update(const std::vector<ViewerReport>& viewers, LossBasedBitrate::Clock::time_point now);

 private:
  struct PerViewer {
    LossBasedBitrate rate;
    std::uint64_t sequence = 0;
    LossBasedBitrate::Clock::time_point heard;  // its newest report, or when it was first seen
  };
  BitrateLimits limits_;
  std::map<std::uint64_t, PerViewer> viewers_;
  int kbps_ = limits_.max_kbps;
};

}  // namespace handpick::camera
