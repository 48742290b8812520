// State shared by the server and its sessions: options, routes and the live WebSocket clients.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "shared/web/web_server.h"

namespace handpick::web {

class LiveSession;
using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;
struct HttpRoute {
  HttpHandler handler;
  RouteAccess access = RouteAccess::kPublic;
};

class ServerContext {
 public:
  explicit ServerContext(WebServerOptions options) : options_(std::move(options)) {}

  const WebServerOptions& options() const { return options_; }
  // Routes are written before Start() and only read afterwards (no lock needed).
  std::map<std::string, HttpRoute>& http_routes() { return http_routes_; }
  std::map<std::string, WebSocketHandlers>& websocket_routes() { return websocket_routes_; }
  // Refused requests by remote address; the I/O thread's only (no lock).
  FailureThrottle& throttle() { return throttle_; }

  std::uint64_t NextClientId() { return next_client_id_.fetch_add(1); }
  void Register(std::uint64_t id, const std::shared_ptr<LiveSession>& session);
  void Unregister(std::uint64_t id);
  std::size_t ClientCount() const;
  // The sessions still alive, for shutdown.
  std::vector<std::shared_ptr<LiveSession>> LiveSessions() const;

 private:
  WebServerOptions options_;
  std::map<std::string, HttpRoute> http_routes_;
  std::map<std::string, WebSocketHandlers> websocket_routes_;
  FailureThrottle throttle_;
  std::atomic<std::uint64_t> next_client_id_{1};
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::weak_ptr<LiveSession>> sessions_;
};

}  // namespace handpick::web
