// One HTTP/1.1 connection: reads requests, answers them from the routes (keep-alive), and hands
// WebSocket upgrades of a registered path to a WebSocketSession, after the access checks of
// access_policy.h. Over plain TCP or, after the TLS handshake, over TLS.
#pragma once

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <memory>
#include <optional>
#include <string>

#include "shared/web/server_context.h"
#include "shared/web/websocket_session.h"

namespace handpick::web {

// NextLayer: PlainStream or TlsStream (instantiated for both in http_session.cc).
template <class NextLayer>
class HttpSession : public std::enable_shared_from_this<HttpSession<NextLayer>> {
 public:
  // `buffer` holds bytes already read from the connection (by the TLS detection).
  HttpSession(NextLayer stream, std::shared_ptr<ServerContext> context,
              boost::beast::flat_buffer buffer);
  // Completes the TLS handshake if any, then reads the first request (I/O thread).
  void Start();

 private:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;

  void ReadRequest();
  void OnRead(boost::beast::error_code error);
  void Upgrade(Request request);
  // Answers `request` with the refusal after the throttle's delay, and logs it if due.
  void Refuse(Request request, const AccessVerdict& verdict);
  RequestIdentity IdentityOf(const Request& request) const;
  HttpResponse Dispatch(const Request& request);
  // `close`: end the connection after this response (refusals).
  void Respond(const Request& request, HttpResponse response, bool close = false);
  void OnWrite(bool keep_alive, boost::beast::error_code error);
  void Shutdown();

  NextLayer stream_;
  std::shared_ptr<ServerContext> context_;
  std::string remote_address_;
  std::string remote_ip_;
  boost::beast::flat_buffer buffer_;
  boost::asio::steady_timer refusal_timer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  boost::beast::http::response<boost::beast::http::string_body> response_;
};

extern template class HttpSession<PlainStream>;
extern template class HttpSession<TlsStream>;

}  // namespace handpick::web
