#include "shared/web/server_context.h"

#include "shared/web/websocket_session.h"

namespace handpick::web {

void ServerContext::Register(std::uint64_t id, const std::shared_ptr<LiveSession>& session) {
  const std::lock_guard lock(mutex_);
  sessions_[id] = session;
}

void ServerContext::Unregister(std::uint64_t id) {
  const std::lock_guard lock(mutex_);
  sessions_.erase(id);
}

std::size_t ServerContext::ClientCount() const {
  const std::lock_guard lock(mutex_);
  return sessions_.size();
}

std::vector<std::shared_ptr<LiveSession>> ServerContext::LiveSessions() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<LiveSession>> live;
  for (const auto& [id, weak] : sessions_) {
    if (auto session = weak.lock()) live.push_back(std::move(session));
  }
  return live;
}

}  // namespace handpick::web
