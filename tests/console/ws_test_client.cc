#include "tests/console/ws_test_client.h"

#include <sys/socket.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <stdexcept>

namespace handpick::console_testing {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
using tcp = asio::ip::tcp;

void SetReceiveTimeout(tcp::socket& socket, std::chrono::milliseconds timeout) {
  timeval tv{static_cast<time_t>(timeout.count() / 1000),
             static_cast<suseconds_t>((timeout.count() % 1000) * 1000)};
  setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

}  // namespace

struct WsTestClient::Impl {
  asio::io_context io;
  beast::websocket::stream<tcp::socket> ws{io};
};

WsTestClient::WsTestClient(std::uint16_t port, const std::string& path)
    : impl_(std::make_unique<Impl>()) {
  beast::error_code ec;
  impl_->ws.next_layer().connect({asio::ip::make_address("127.0.0.1"), port}, ec);
  if (!ec) impl_->ws.handshake("127.0.0.1:" + std::to_string(port), path, ec);
  if (ec)
    throw std::runtime_error("websocket to port " + std::to_string(port) + ": " + ec.message());
}

WsTestClient::~WsTestClient() {
  beast::error_code ec;
  impl_->ws.next_layer().shutdown(tcp::socket::shutdown_both, ec);
}

void WsTestClient::SendText(const std::string& text) {
  impl_->ws.text(true);
  impl_->ws.write(asio::buffer(text));
}

std::optional<std::string> WsTestClient::ReadText(std::chrono::milliseconds timeout) {
  SetReceiveTimeout(impl_->ws.next_layer(), timeout);
  beast::flat_buffer buffer;
  beast::error_code ec;
  impl_->ws.read(buffer, ec);
  if (ec) return std::nullopt;
  return beast::buffers_to_string(buffer.data());
}

std::pair<int, std::string> HttpGet(std::uint16_t port, const std::string& path) {
  asio::io_context io;
  tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  SetReceiveTimeout(socket, std::chrono::seconds(10));
  beast::http::request<beast::http::string_body> request{beast::http::verb::get, path, 11};
  request.set(beast::http::field::host, "127.0.0.1");
  beast::http::write(socket, request);
  beast::flat_buffer buffer;
  beast::http::response<beast::http::string_body> response;
  beast::http::read(socket, buffer, response);
  return {static_cast<int>(response.result_int()), response.body()};
}

}  // namespace handpick::console_testing
