// HTTP/1.1 and WebSocket (RFC 6455) server on one I/O thread, for browser and tool front ends,
// over plain TCP or TLS. Handlers run on the server's I/O thread and must not block. Sends never
// block the caller: each client has a bounded queue, and a client over its limit loses messages
// (the send returns false) or is closed by the idle timeout; it never stalls other clients or
// the caller. Access (shared/web/access_policy.h): every WebSocket upgrade is checked for its
// Host and Origin and needs the token; HTTP routes registered as kTokenRequired need the token.
// Refusals are answered with the reason, logged at most once a minute per address, and come
// later and later for an address that keeps failing.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shared/web/access_policy.h"
#include "shared/web/tls_identity.h"

namespace handpick::web {

// One HTTP request as the handler sees it (the body is read completely first).
struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // "/state" (no query)
  std::string query;   // "a=1&b=2" (may be empty)
  std::string body;
  std::string remote_address;  // "127.0.0.1:51234"
};

// What a handler answers; Content-Length, Server and keep-alive are filled in by the server.
struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra headers
};

// One connected WebSocket client, shared_ptr-owned; every member is thread-safe.
class WebSocketClient {
 public:
  virtual ~WebSocketClient() = default;
  // Unique per server run, from 1.
  virtual std::uint64_t id() const = 0;
  virtual std::string remote_address() const = 0;
  // Queue a message; never blocks. false = dropped because the client is over its queue limit
  // (or already closing).
  virtual bool SendText(std::string text) = 0;
  virtual bool SendBinary(std::string bytes) = 0;
  // Bytes accepted by Send* and not yet written to the socket.
  virtual std::size_t queued_bytes() const = 0;
  // Sends what is queued, then a close frame with `reason` (normal closure).
  virtual void Close(std::string_view reason) = 0;
};
using ClientPtr = std::shared_ptr<WebSocketClient>;

// Callbacks of one WebSocket endpoint; all run on the I/O thread and may be empty.
struct WebSocketHandlers {
  // Required Sec-WebSocket-Protocol (e.g. "foxglove.websocket.v1"); empty = none required.
  std::string subprotocol;
  std::function<void(const ClientPtr&)> on_open;
  std::function<void(const ClientPtr&, std::string_view text)> on_text;
  std::function<void(const ClientPtr&, std::string_view bytes)> on_binary;
  // Called once per opened client when its connection ends, whatever the cause.
  std::function<void(const ClientPtr&)> on_close;
};

struct WebServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 0;  // 0 = any free port (see port())
  std::size_t max_queued_bytes_per_client = 8u << 20;
  std::string server_name = "handpick";
  AccessPolicy access;
  // HTTPS and WSS only: a plain-text request is answered with a short text saying so.
  std::optional<TlsFiles> tls;
};

enum class RouteAccess { kPublic, kTokenRequired };

class WebServer {
 public:
  explicit WebServer(WebServerOptions options);
  ~WebServer();  // Stop()
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Register before Start(). Exact path match. Unknown paths → 404 with a short text.
  void HandleHttp(std::string path, std::function<HttpResponse(const HttpRequest&)> handler,
                  RouteAccess access = RouteAccess::kPublic);
  void HandleWebSocket(std::string path, WebSocketHandlers handlers);
  // Binds and starts; throws std::runtime_error with a clear message, e.g.
  // "cannot listen on 127.0.0.1:8470: address already in use (choose another port)", or
  // when the TLS certificate or key cannot be loaded.
  void Start();
  // Closes every client (close frame, then the socket after a grace period) and joins the
  // I/O thread. Idempotent.
  void Stop();
  std::uint16_t port() const;  // the bound port after Start()
  std::size_t client_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace handpick::web
