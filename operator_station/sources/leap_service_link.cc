#include "operator_station/sources/leap_service_link.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <optional>
#include <thread>

namespace handpick::sources {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

// A frame of the v2 service is a few kB; anything far larger is not a Leap message.
constexpr std::size_t kMaxMessageBytes = 1u << 20;
constexpr auto kConnectTimeout = std::chrono::seconds(2);

}  // namespace

// Everything runs on `thread`: one connection attempt or connection at a time, a chain of
// asynchronous operations that always has one pending (a read, a write or the retry timer).
struct LeapServiceLink::Impl {
  Impl(LeapServiceLinkOptions o, LeapServiceLinkHandlers h)
      : options(std::move(o)), handlers(std::move(h)), retry_delay(options.first_retry_delay) {}

  void Connect();
  void OnResolved(beast::error_code error, const tcp::resolver::results_type& results);
  void OnConnected(beast::error_code error);
  void OnHandshake(beast::error_code error);
  void SendGreeting(std::size_t index);
  void Read();
  void OnRead(beast::error_code error);
  void ArmQuietTimer();
  void Lost(const std::string& what, beast::error_code error);

  LeapServiceLinkOptions options;
  LeapServiceLinkHandlers handlers;
  asio::io_context io;
  tcp::resolver resolver{io};
  std::optional<websocket::stream<beast::tcp_stream>> ws;
  beast::flat_buffer buffer;
  asio::steady_timer retry_timer{io};
  asio::steady_timer quiet_timer{io};
  std::chrono::milliseconds retry_delay;
  std::uint64_t connection = 0;  // which connection a quiet timer belongs to
  std::thread thread;
};

void LeapServiceLink::Impl::Connect() {
  ++connection;
  ws.emplace(io);
  buffer.clear();
  resolver.async_resolve(options.url.host, std::to_string(options.url.port),
                         [this](beast::error_code error, tcp::resolver::results_type results) {
                           OnResolved(error, results);
                         });
}

void LeapServiceLink::Impl::OnResolved(beast::error_code error,
                                       const tcp::resolver::results_type& results) {
  if (error) return Lost("cannot resolve " + options.url.host, error);
  beast::get_lowest_layer(*ws).expires_after(kConnectTimeout);
  beast::get_lowest_layer(*ws).async_connect(
      results, [this](beast::error_code e, const tcp::endpoint&) { OnConnected(e); });
}

void LeapServiceLink::Impl::OnConnected(beast::error_code error) {
  if (error) return Lost("cannot connect to " + options.url.ToString(), error);
  beast::get_lowest_layer(*ws).socket().set_option(tcp::no_delay(true), error);
  beast::get_lowest_layer(*ws).expires_never();
  auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::client);
  timeouts.handshake_timeout = kConnectTimeout;
  timeouts.idle_timeout = options.dead_after;
  timeouts.keep_alive_pings = true;
  ws->set_option(timeouts);
  ws->read_message_max(kMaxMessageBytes);
  const std::string host = options.url.host + ":" + std::to_string(options.url.port);
  ws->async_handshake(host, options.url.path, [this](beast::error_code e) { OnHandshake(e); });
}

void LeapServiceLink::Impl::OnHandshake(beast::error_code error) {
  if (error) return Lost("WebSocket handshake with " + options.url.ToString() + " failed", error);
  retry_delay = options.first_retry_delay;
  ws->text(true);
  if (handlers.on_connected) handlers.on_connected();
  ArmQuietTimer();
  Read();
  SendGreeting(0);
}

// Writes run beside the read loop (Beast allows one read and one write at a time).
void LeapServiceLink::Impl::SendGreeting(std::size_t index) {
  if (index >= options.greeting.size()) return;
  ws->async_write(asio::buffer(options.greeting[index]),
                  [this, index, id = connection](beast::error_code error, std::size_t) {
                    if (!error && id == connection) SendGreeting(index + 1);
                  });
}

void LeapServiceLink::Impl::Read() {
  ws->async_read(buffer, [this](beast::error_code error, std::size_t) { OnRead(error); });
}

void LeapServiceLink::Impl::OnRead(beast::error_code error) {
  if (error) return Lost("the connection to " + options.url.ToString() + " ended", error);
  if (ws->got_text() && handlers.on_message) {
    const auto data = buffer.cdata();
    handlers.on_message(std::string_view(static_cast<const char*>(data.data()), data.size()));
  }
  buffer.consume(buffer.size());
  ArmQuietTimer();
  Read();
}

void LeapServiceLink::Impl::ArmQuietTimer() {
  quiet_timer.expires_after(options.quiet_after);
  quiet_timer.async_wait([this, id = connection](beast::error_code error) {
    if (!error && id == connection && handlers.on_quiet) handlers.on_quiet();
  });
}

void LeapServiceLink::Impl::Lost(const std::string& what, beast::error_code error) {
  ++connection;  // the old connection's pending timer and writes are now stale
  quiet_timer.cancel();
  beast::error_code ignored;
  if (ws) beast::get_lowest_layer(*ws).socket().close(ignored);
  if (handlers.on_lost) handlers.on_lost(what + ": " + error.message());
  retry_timer.expires_after(retry_delay);
  retry_delay = std::min(retry_delay * 2, options.max_retry_delay);
  retry_timer.async_wait([this](beast::error_code e) {
    if (!e) Connect();
  });
}

LeapServiceLink::LeapServiceLink(LeapServiceLinkOptions options, LeapServiceLinkHandlers handlers)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(handlers))) {
  asio::post(impl_->io, [impl = impl_.get()] { impl->Connect(); });
  impl_->thread = std::thread([impl = impl_.get()] { impl->io.run(); });
}

LeapServiceLink::~LeapServiceLink() {
  impl_->io.stop();
  impl_->thread.join();
}

}  // namespace handpick::sources
