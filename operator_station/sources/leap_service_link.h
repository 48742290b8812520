// The WebSocket connection to the Leap tracking service, on its own thread (Boost.Beast, the
// library the console's server is built on). It connects, sends the greeting messages, hands
// every text message to a callback, reconnects with back-off (doubling up to a cap) whenever
// the service is not there or goes away, and says when the service has been quiet for a while.
// The callbacks run on the link's thread, one at a time; they must not block.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "operator_station/sources/leap_service_url.h"

namespace handpick::sources {

struct LeapServiceLinkOptions {
  LeapServiceUrl url;
  std::vector<std::string> greeting;                 // sent in order after each handshake
  std::chrono::milliseconds first_retry_delay{100};  // back-off after the first failure
  std::chrono::milliseconds max_retry_delay{2000};   // back-off cap
  std::chrono::milliseconds quiet_after{250};        // no message this long: on_quiet
  std::chrono::milliseconds dead_after{2000};        // no message nor pong this long: drop
};

struct LeapServiceLinkHandlers {
  std::function<void()> on_connected;                     // handshake done, greeting queued
  std::function<void(std::string_view text)> on_message;  // one text message
  std::function<void(const std::string& why)> on_lost;    // a connection or attempt failed
  std::function<void()> on_quiet;                         // once per silence of quiet_after
};

class LeapServiceLink {
 public:
  // Starts the thread, which connects at once.
  LeapServiceLink(LeapServiceLinkOptions options, LeapServiceLinkHandlers handlers);
  // Stops the thread; no callback runs after it returns.
  ~LeapServiceLink();
  LeapServiceLink(const LeapServiceLink&) = delete;
  LeapServiceLink& operator=(const LeapServiceLink&) = delete;

 private:
  struct Impl;  // the Asio objects, kept out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace handpick::sources
