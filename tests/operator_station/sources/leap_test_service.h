// A stand-in for the Leap tracking service in tests: a real WebSocket server (shared/web, over
// TCP on the loopback interface) that speaks protocol version 6 like the Leap service 2–4 does
// (version announcement and device event on connect, then one frame per message) and serves a
// recording's frames at their recorded pace or faster. The test drives it: it sends, stops,
// restarts and drops the client when the test says so.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "shared/web/web_server.h"

namespace handpick::sources::testing {

// One frame of a recording as the service would send it.
struct ServedFrame {
  std::string text;
  std::int64_t timestamp_us = 0;
};

class LeapTestService {
 public:
  static constexpr char kServiceVersion[] = "2.3.1+handpick-test";

  // The frames of a Leap recording (its header line left out); throws if it cannot be read.
  static std::vector<ServedFrame> LoadFrames(const std::filesystem::path& recording);

  // Starts on `port` (0: a free port below the ephemeral range, then kept for restarts).
  explicit LeapTestService(std::uint16_t port = 0);
  ~LeapTestService();

  // (Re)starts on the same port; Stop() takes the service away, closing every client.
  void Start();
  void Stop();

  std::uint16_t port() const { return port_; }
  // ws://127.0.0.1:PORT/v6.json
  std::string url() const;

  // Waits until `count` clients have connected since construction (and were greeted); false on
  // timeout.
  bool WaitForConnections(int count, std::chrono::milliseconds timeout);
  // Sends one text message to the client; false when none is connected or it fell behind.
  bool Send(const std::string& text);
  // The service's device event (protocol 6: {"event":{"type":"deviceEvent","state":...}}).
  bool SendDeviceEvent(bool attached, bool streaming);
  // Sends `frames` paced by their timestamps, `speed` times faster than recorded (0: at once);
  // returns how many were sent.
  std::size_t Stream(const std::vector<ServedFrame>& frames, double speed);
  // Closes the client's connection (the service stays up).
  void DropClient();
  // The messages the client sent, in order.
  std::vector<std::string> received() const;
  // How many clients have connected since construction.
  int connections() const;

 private:
  void OnOpen(const web::ClientPtr& client);
  web::ClientPtr Client() const;

  std::uint16_t port_;
  std::unique_ptr<web::WebServer> server_;
  mutable std::mutex mutex_;
  web::ClientPtr client_;
  std::vector<std::string> received_;
  int connections_ = 0;
};

}  // namespace handpick::sources::testing
