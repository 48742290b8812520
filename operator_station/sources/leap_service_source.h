// Hand frames from the Leap tracking service's WebSocket (JSON protocol version 6: the Leap
// service 2–4 and Ultraleap's tracking WebSocket server for the current SDK), as
// `--source ws://HOST:PORT[/PATH]`. The connection runs on its own thread (LeapServiceLink)
// and reconnects with back-off whenever the service restarts; decoded frames wait in a
// fixed-size queue for Next(), so the control path neither allocates nor waits past its
// timeout. A gap in the frames (silence, the device detached, the service gone) is delivered
// as one frame without a hand, never as the last frame repeated; frame timestamps keep
// increasing across reconnections.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "operator_station/sources/hand_source_interface.h"
#include "operator_station/sources/leap_service_link.h"
#include "operator_station/sources/leap_service_reader.h"
#include "operator_station/sources/leap_service_url.h"
#include "shared/logging/logging.h"

namespace handpick::sources {

struct LeapServiceSourceOptions {
  LeapServiceUrl url;
  HandPreference hand_preference = HandPreference::kPreferRight;
  bool enable_service_gestures = false;              // ask for the service's own gestures
  std::chrono::milliseconds first_retry_delay{100};  // reconnection back-off, doubling …
  std::chrono::milliseconds max_retry_delay{2000};   // … up to this
  std::chrono::milliseconds hand_gap{250};           // no frame this long: "no hand"
};

class LeapServiceSource final : public HandSourceInterface {
 public:
  static constexpr std::size_t kQueueCapacity = 64;

  // Starts connecting at once; never throws for an absent service (it is retried).
  explicit LeapServiceSource(LeapServiceSourceOptions options);
  ~LeapServiceSource() override;
  LeapServiceSource(const LeapServiceSource&) = delete;
  LeapServiceSource& operator=(const LeapServiceSource&) = delete;

  // kFrame for each decoded frame (and one no-hand frame per gap); kDeviceLost once for each
  // loss of the device or the service; kNoFrame when nothing came within `timeout`.
  SourceStatus Next(hand::HandFrame* out, std::chrono::microseconds timeout) override;
  SourceHealth Health() const override;
  SourceState State() const override;
  std::string Describe() const override;

  // The serviceVersion of the last announcement ("" before one).
  std::string service_version() const;

 private:
  // The link's callbacks, on its thread.
  void OnConnected();
  void OnMessage(std::string_view text);
  void OnDevice(const LeapDeviceReport& device);
  void OnLost(const std::string& why);
  void OnQuiet();
  // Link thread: stamps, orders and queues the decoded frame in scratch_.
  void AcceptFrame();
  // Link thread: queues one frame without a hand if the last one delivered had a hand.
  void EndHand(const char* why);
  void Remember(const hand::HandFrame& frame);
  void Skip(const std::string& why);
  // With mutex_ held.
  void Push(const hand::HandFrame& frame);
  void ReportLoss(SourceState state, const std::string& what);
  void EnterState(SourceState state, bool connected);

  const LeapServiceSourceOptions options_;
  const std::string url_text_;
  std::shared_ptr<spdlog::logger> log_;

  // Link thread only.
  LeapServiceReader reader_;
  hand::HandFrame scratch_;
  LeapServiceGestures gestures_;
  bool new_connection_ = true;
  bool has_last_ = false;
  bool last_had_hand_ = false;
  std::int64_t last_frame_id_ = 0;
  std::int64_t last_timestamp_us_ = 0;  // as delivered (offset applied)
  std::int64_t last_receive_us_ = 0;
  std::int64_t timestamp_offset_us_ = 0;  // service clock → delivered timeline
  logging::LogThrottle skip_log_throttle_{std::chrono::seconds(1)};

  // Shared between the link thread and Next().
  mutable std::mutex mutex_;
  std::condition_variable frame_ready_;
  std::array<hand::HandFrame, kQueueCapacity> queue_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  bool loss_to_report_ = false;
  SourceHealth health_;
  std::string service_version_;

  std::unique_ptr<LeapServiceLink> link_;  // last: its thread stops before the rest goes
};

}  // namespace handpick::sources
