// One accepted WebSocket connection: reads messages into the handlers and writes a bounded
// queue of outgoing messages, one async write at a time, all on the server's I/O thread.
// Handlers see it through a ClientHandle (see client_handle.h). Over plain TCP or over TLS.
#pragma once

#include <atomic>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <memory>
#include <string>

#include "shared/web/server_context.h"
#include "shared/web/web_server.h"

namespace handpick::web {

using PlainStream = boost::beast::tcp_stream;
using TlsStream = boost::beast::ssl_stream<boost::beast::tcp_stream>;

// A live WebSocket as the server and the clients' handles reach it, whatever it runs over.
class LiveSession {
 public:
  virtual ~LiveSession() = default;
  // Queue a message from any thread; false when over the queue limit or closing.
  virtual bool Enqueue(std::string bytes, bool binary) = 0;
  virtual std::size_t queued_bytes() const = 0;
  // Flushes the queue, then starts the close handshake with `reason` (any thread).
  virtual void Close(std::string_view reason) = 0;
  // Drops the TCP connection at once (I/O thread), for a server stop after the grace period.
  virtual void ForceClose() = 0;
};

// NextLayer: PlainStream or TlsStream (instantiated for both in websocket_session.cc).
template <class NextLayer>
class WebSocketSession final : public LiveSession,
                               public std::enable_shared_from_this<WebSocketSession<NextLayer>> {
 public:
  using Stream = boost::beast::websocket::stream<NextLayer>;

  WebSocketSession(NextLayer stream, std::shared_ptr<ServerContext> context,
                   const WebSocketHandlers& handlers, std::string remote_address);

  // Completes the upgrade of `request` (I/O thread); on success registers and calls on_open.
  void Accept(boost::beast::http::request<boost::beast::http::string_body> request);

  bool Enqueue(std::string bytes, bool binary) override;
  std::size_t queued_bytes() const override { return queued_bytes_.load(); }
  void Close(std::string_view reason) override;
  void ForceClose() override;

 private:
  struct Outgoing {
    std::string bytes;
    bool binary = false;
  };

  bool ReserveQueueSpace(std::size_t size);
  void PushOutgoing(Outgoing message);
  void OnAccept(boost::beast::error_code error);
  void ReadNext();
  void OnRead(boost::beast::error_code error);
  void WriteNext();
  void OnWrite(boost::beast::error_code error);
  void Finish();

  Stream ws_;
  std::shared_ptr<ServerContext> context_;
  const WebSocketHandlers& handlers_;  // owned by the context's routes, outlives sessions
  const std::string remote_address_;
  const std::uint64_t id_;
  ClientPtr client_;  // the handle given to the handlers, created on accept
  std::atomic<std::size_t> queued_bytes_{0};
  std::atomic<bool> accepting_sends_{false};  // open and no close requested
  // The rest is touched on the I/O thread only.
  boost::beast::flat_buffer read_buffer_;
  std::deque<Outgoing> queue_;
  bool writing_ = false;
  bool close_requested_ = false;
  bool closing_ = false;
  bool finished_ = false;
  std::string close_reason_;
};

extern template class WebSocketSession<PlainStream>;
extern template class WebSocketSession<TlsStream>;

}  // namespace handpick::web
