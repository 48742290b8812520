#include "shared/web/client_handle.h"

#include "shared/web/websocket_session.h"

namespace handpick::web {

ClientHandle::ClientHandle(std::weak_ptr<LiveSession> session, std::uint64_t id,
                           std::string remote_address)
    : session_(std::move(session)), id_(id), remote_address_(std::move(remote_address)) {}

bool ClientHandle::SendText(std::string text) {
  const auto session = session_.lock();
  return session && session->Enqueue(std::move(text), false);
}

bool ClientHandle::SendBinary(std::string bytes) {
  const auto session = session_.lock();
  return session && session->Enqueue(std::move(bytes), true);
}

std::size_t ClientHandle::queued_bytes() const {
  const auto session = session_.lock();
  return session ? session->queued_bytes() : 0;
}

void ClientHandle::Close(std::string_view reason) {
  if (const auto session = session_.lock()) session->Close(reason);
}

}  // namespace handpick::web
