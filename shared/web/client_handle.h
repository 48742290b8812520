// The ClientPtr handed to handlers: forwards to its session through a weak reference, so
// holding a client never keeps a closed connection (or its socket) alive.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "shared/web/web_server.h"

namespace handpick::web {

class LiveSession;

class ClientHandle final : public WebSocketClient {
 public:
  ClientHandle(std::weak_ptr<LiveSession> session, std::uint64_t id, std::string remote_address);

  std::uint64_t id() const override { return id_; }
  std::string remote_address() const override { return remote_address_; }
  bool SendText(std::string text) override;
  bool SendBinary(std::string bytes) override;
  std::size_t queued_bytes() const override;
  void Close(std::string_view reason) override;

 private:
  const std::weak_ptr<LiveSession> session_;
  const std::uint64_t id_;
  const std::string remote_address_;
};

}  // namespace handpick::web
