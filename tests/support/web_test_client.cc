#include "tests/support/web_test_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/ssl.hpp>

namespace handpick::web::testing {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

tcp::endpoint Loopback(std::uint16_t port) {
  return tcp::endpoint(asio::ip::make_address("127.0.0.1"), port);
}

std::string OriginOf(const WsHandshake& handshake) {
  if (handshake.origin) return *handshake.origin;
  return (handshake.tls ? "https://" : "http://") + handshake.host;
}

template <class Stream>
HttpReply Exchange(Stream& stream, http::request<http::string_body>& request) {
  request.prepare_payload();
  http::write(stream, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(stream, buffer, response);
  HttpReply reply;
  reply.status = static_cast<int>(response.result_int());
  reply.content_type = std::string(response[http::field::content_type]);
  reply.body = response.body();
  reply.fields = response.base();
  return reply;
}

struct TlsClient {
  asio::ssl::context tls{asio::ssl::context::tls_client};
  beast::ssl_stream<beast::tcp_stream> stream;
  TlsClient(asio::io_context& io, std::uint16_t port) : stream(io, tls) {
    tls.set_verify_mode(asio::ssl::verify_none);
    beast::get_lowest_layer(stream).connect(Loopback(port));
    stream.handshake(asio::ssl::stream_base::client);
  }
};

}  // namespace

std::string HttpReply::header(const std::string& name) const {
  const auto found = fields.find(name);
  return found == fields.end() ? std::string() : std::string(found->value());
}

HttpReply HttpCall(std::uint16_t port, http::verb method, const std::string& target,
                   const std::string& body) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(Loopback(port));
  http::request<http::string_body> request(method, target, 11);
  request.set(http::field::host, "127.0.0.1");
  request.body() = body;
  return Exchange(stream, request);
}

HttpReply HttpsCall(std::uint16_t port, http::verb method, const std::string& target) {
  asio::io_context io;
  TlsClient client(io, port);
  http::request<http::string_body> request(method, target, 11);
  request.set(http::field::host, "127.0.0.1");
  return Exchange(client.stream, request);
}

UpgradeReply TryUpgrade(std::uint16_t port, const std::string& path,
                        const WsHandshake& handshake) {
  http::request<http::string_body> request(http::verb::get, path, 11);
  request.set(http::field::host, handshake.host);
  request.set(http::field::connection, "Upgrade");
  request.set(http::field::upgrade, "websocket");
  request.set(http::field::sec_websocket_version, "13");
  request.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  if (const std::string origin = OriginOf(handshake); !origin.empty()) {
    request.set(http::field::origin, origin);
  }
  if (!handshake.subprotocol.empty()) {
    request.set(http::field::sec_websocket_protocol, handshake.subprotocol);
  }
  asio::io_context io;
  HttpReply reply;
  if (handshake.tls) {
    TlsClient client(io, port);
    reply = Exchange(client.stream, request);
  } else {
    beast::tcp_stream stream(io);
    stream.connect(Loopback(port));
    reply = Exchange(stream, request);
  }
  return {.status = reply.status, .body = reply.body};
}

WsTestClient::WsTestClient(std::uint16_t port, const std::string& path,
                           const WsHandshake& handshake) {
  beast::get_lowest_layer(ws_).connect(Loopback(port));
  ws_.set_option(websocket::stream_base::decorator(
      [subprotocol = handshake.subprotocol, origin = OriginOf(handshake)](
          websocket::request_type& req) {
        if (!subprotocol.empty()) req.set(http::field::sec_websocket_protocol, subprotocol);
        if (!origin.empty()) req.set(http::field::origin, origin);
      }));
  websocket::response_type response;
  ws_.handshake(response, handshake.host, path);
  selected_subprotocol_ = std::string(response[http::field::sec_websocket_protocol]);
}

void WsTestClient::SendText(const std::string& text) {
  ws_.text(true);
  ws_.write(asio::buffer(text));
}

void WsTestClient::SendBinary(const std::string& bytes) {
  ws_.binary(true);
  ws_.write(asio::buffer(bytes));
}

std::optional<std::string> WsTestClient::Read() {
  buffer_.clear();
  beast::error_code error;
  ws_.read(buffer_, error);
  if (error) return std::nullopt;
  last_was_binary_ = ws_.got_binary();
  return beast::buffers_to_string(buffer_.data());
}

std::optional<std::string> WsTestClient::Read(std::chrono::milliseconds timeout) {
  buffer_.clear();
  std::optional<std::string> message;
  bool done = false;
  ws_.async_read(buffer_, [&](beast::error_code error, std::size_t) {
    done = true;
    if (!error) message = beast::buffers_to_string(buffer_.data());
  });
  io_.restart();
  io_.run_for(timeout);
  if (!done) {
    beast::get_lowest_layer(ws_).cancel();
    io_.restart();
    io_.run();
  }
  last_was_binary_ = ws_.got_binary();
  return message;
}

bool WsTestClient::PingPong(const std::string& payload) {
  bool got_pong = false;
  ws_.control_callback([&](websocket::frame_type kind, beast::string_view data) {
    if (kind == websocket::frame_type::pong && data == payload) got_pong = true;
  });
  ws_.ping(websocket::ping_data(payload.c_str()));
  // A read returns only for data or close, so ask the server for one data message to echo.
  SendText("after-ping");
  Read();
  ws_.control_callback();
  return got_pong;
}

void WsTestClient::Close() {
  beast::error_code ignored;
  ws_.close(websocket::close_code::normal, ignored);
}

}  // namespace handpick::web::testing
