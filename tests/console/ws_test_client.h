// A blocking WebSocket client for tests (Boost.Beast): connect, send text, read text with a
// timeout. Test support only; the console itself never blocks like this.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace handpick::console_testing {

class WsTestClient {
 public:
  // Connects to ws://127.0.0.1:`port``path`; throws std::runtime_error on failure.
  WsTestClient(std::uint16_t port, const std::string& path);
  ~WsTestClient();

  void SendText(const std::string& text);
  // The next text message, or nullopt after `timeout` or when the server closed.
  std::optional<std::string> ReadText(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// GET http://127.0.0.1:`port``path`; returns the status and body (throws on failure).
std::pair<int, std::string> HttpGet(std::uint16_t port, const std::string& path);

}  // namespace handpick::console_testing
