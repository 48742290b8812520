// One HTTP/1.1 connection: reads requests, answers them from the routes (keep-alive), and hands
// WebSocket upgrades of a registered path to a WebSocketSession.
#pragma once

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <memory>
#include <optional>
#include <string>

#include "shared/web/server_context.h"

namespace handpick::web {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket socket, std::shared_ptr<ServerContext> context);
  // Starts reading the first request (I/O thread).
  void Start();

 private:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;

  void ReadRequest();
  void OnRead(boost::beast::error_code error);
  void Upgrade(Request request);
  HttpResponse Dispatch(const Request& request) const;
  void Respond(const Request& request, HttpResponse response);
  void OnWrite(bool keep_alive, boost::beast::error_code error);

  boost::beast::tcp_stream stream_;
  std::shared_ptr<ServerContext> context_;
  std::string remote_address_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  boost::beast::http::response<boost::beast::http::string_body> response_;
};

}  // namespace handpick::web
