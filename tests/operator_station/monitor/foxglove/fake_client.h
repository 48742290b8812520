// A WebSocketClient that records what the bridge sends, with a switch to refuse messages like
// a client whose queue is full.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "shared/web/web_server.h"

namespace handpick::foxglove_bridge::testing {

class FakeClient final : public web::WebSocketClient {
 public:
  explicit FakeClient(std::uint64_t id) : id_(id) {}

  std::uint64_t id() const override { return id_; }
  std::string remote_address() const override { return "127.0.0.1:" + std::to_string(id_); }
  bool SendText(std::string text) override { return Record(texts_, std::move(text)); }
  bool SendBinary(std::string bytes) override { return Record(binaries_, std::move(bytes)); }
  std::size_t queued_bytes() const override { return 0; }
  void Close(std::string_view reason) override {
    const std::lock_guard lock(mutex_);
    close_reason_ = std::string(reason);
  }

  void set_full(bool full) { full_ = full; }
  std::vector<std::string> texts() const {
    const std::lock_guard lock(mutex_);
    return texts_;
  }
  std::vector<std::string> binaries() const {
    const std::lock_guard lock(mutex_);
    return binaries_;
  }
  std::string close_reason() const {
    const std::lock_guard lock(mutex_);
    return close_reason_;
  }

 private:
  bool Record(std::vector<std::string>& into, std::string message) {
    if (full_) return false;
    const std::lock_guard lock(mutex_);
    into.push_back(std::move(message));
    return true;
  }

  const std::uint64_t id_;
  std::atomic<bool> full_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> texts_;
  std::vector<std::string> binaries_;
  std::string close_reason_;
};

}  // namespace handpick::foxglove_bridge::testing
