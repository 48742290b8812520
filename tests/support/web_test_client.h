// Blocking Beast clients for the web server tests: one HTTP(S) request, a raw WebSocket upgrade
// attempt, or a WebSocket client, each with the Host and Origin a browser page would send (or
// any other, to test the server's refusals).
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace handpick::web::testing {

struct HttpReply {
  int status = 0;
  std::string content_type;
  std::string body;
  std::string header(const std::string& name) const;
  boost::beast::http::fields fields;
};

// Sends one request to 127.0.0.1:port and reads the reply (throws on a transport error).
HttpReply HttpCall(std::uint16_t port, boost::beast::http::verb method, const std::string& target,
                   const std::string& body = {});
// The same over TLS, accepting any certificate (the tests check the fingerprint apart).
HttpReply HttpsCall(std::uint16_t port, boost::beast::http::verb method, const std::string& target);

// What a WebSocket handshake sends besides the path (which carries the query, "?token=...").
struct WsHandshake {
  std::string subprotocol;            // offered when not empty
  std::string host = "127.0.0.1";     // the Host header
  std::optional<std::string> origin;  // nullopt: a page of the server, "http://" + host; "": none
  bool tls = false;                   // the origin's scheme is https (TryUpgrade: over TLS)
};

// One upgrade request, answered: 101 when the server accepted, else its status and text.
struct UpgradeReply {
  int status = 0;
  std::string body;
};
UpgradeReply TryUpgrade(std::uint16_t port, const std::string& path, const WsHandshake& handshake);

class WsTestClient {
 public:
  // Connects to ws://127.0.0.1:port/path as `handshake` says; throws on failure
  // (boost::system::system_error, e.g. websocket::error::upgrade_declined).
  WsTestClient(std::uint16_t port, const std::string& path, const WsHandshake& handshake);
  WsTestClient(std::uint16_t port, const std::string& path, const std::string& subprotocol = {})
      : WsTestClient(port, path, WsHandshake{.subprotocol = subprotocol}) {}

  // The subprotocol the server selected ("" if none).
  const std::string& selected_subprotocol() const { return selected_subprotocol_; }
  void SendText(const std::string& text);
  void SendBinary(const std::string& bytes);
  // Next data message; nullopt once the server closed the connection (see close_reason()).
  std::optional<std::string> Read();
  // The same, or nullopt when nothing arrived for `timeout` (the connection is then unusable).
  std::optional<std::string> Read(std::chrono::milliseconds timeout);
  bool last_was_binary() const { return last_was_binary_; }
  boost::beast::websocket::close_reason close_reason() const { return ws_.reason(); }
  // Sends a ping and reads until the matching pong arrives; true if it did.
  bool PingPong(const std::string& payload);
  void Close();
  // The raw socket, e.g. to shrink its receive buffer.
  boost::asio::ip::tcp::socket& socket() { return boost::beast::get_lowest_layer(ws_).socket(); }

 private:
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_{io_};
  boost::beast::flat_buffer buffer_;
  std::string selected_subprotocol_;
  bool last_was_binary_ = false;
};

}  // namespace handpick::web::testing
