#include "tests/web/web_test_client.h"

#include <boost/asio/connect.hpp>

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

WsTestClient::WsTestClient(std::uint16_t port, const std::string& path,
                           const std::string& subprotocol) {
  beast::get_lowest_layer(ws_).connect(Loopback(port));
  ws_.set_option(websocket::stream_base::decorator([subprotocol](websocket::request_type& req) {
    if (!subprotocol.empty()) req.set(http::field::sec_websocket_protocol, subprotocol);
  }));
  websocket::response_type response;
  ws_.handshake(response, "127.0.0.1", path);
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
