#include "shared/web/web_server.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core/detect_ssl.hpp>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "shared/app/thread_priority.h"
#include "shared/logging/logging.h"
#include "shared/web/http_session.h"
#include "shared/web/server_context.h"
#include "shared/web/websocket_session.h"

namespace handpick::web {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

// How long Stop() waits for clients to answer the close frame before dropping them.
constexpr auto kCloseGrace = 1s;

[[noreturn]] void ThrowListenError(const WebServerOptions& options, const std::string& why,
                                   const std::string& hint) {
  throw std::runtime_error("cannot listen on " + options.bind_address + ":" +
                           std::to_string(options.port) + ": " + why + " (" + hint + ")");
}

// Waits until the server has no WebSocket client left or `timeout` passed.
bool WaitForNoClients(const ServerContext& context, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (context.ClientCount() > 0) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

asio::ssl::context LoadTls(const TlsFiles& files) {
  asio::ssl::context tls(asio::ssl::context::tls_server);
  tls.set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                  asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 |
                  asio::ssl::context::no_tlsv1_1);
  boost::system::error_code error;
  if (tls.use_certificate_chain_file(files.certificate_file, error)) {
    throw std::runtime_error("cannot load the TLS certificate " + files.certificate_file + ": " +
                             error.message() + " (give a PEM certificate chain)");
  }
  if (tls.use_private_key_file(files.private_key_file, asio::ssl::context::pem, error)) {
    throw std::runtime_error("cannot load the TLS key " + files.private_key_file + ": " +
                             error.message() + " (give the certificate's PEM private key)");
  }
  return tls;
}

// The first bytes of a connection to a TLS-only server: a TLS handshake goes on to an
// HttpSession over TLS; anything else (plain HTTP) gets a plain-text answer saying to use
// https:// and is closed, so a user who typed http:// learns why nothing else works.
class TlsDetector : public std::enable_shared_from_this<TlsDetector> {
 public:
  TlsDetector(tcp::socket socket, std::shared_ptr<ServerContext> context, asio::ssl::context& tls)
      : stream_(std::move(socket)), context_(std::move(context)), tls_(tls) {}

  void Start() {
    stream_.expires_after(10s);
    beast::async_detect_ssl(stream_, buffer_,
                            [self = shared_from_this()](beast::error_code error, bool is_tls) {
                              self->OnDetected(error, is_tls);
                            });
  }

 private:
  void OnDetected(beast::error_code error, bool is_tls) {
    if (error) return;
    if (is_tls) {
      std::make_shared<HttpSession<TlsStream>>(TlsStream(std::move(stream_), tls_), context_,
                                               std::move(buffer_))
          ->Start();
      return;
    }
    beast::error_code ignored;
    const auto local = stream_.socket().local_endpoint(ignored);
    const std::string body = "this server speaks HTTPS only: open https://" +
                             local.address().to_string() + ":" + std::to_string(local.port()) +
                             "/ (wss:// for WebSockets)\n";
    answer_ =
        "HTTP/1.1 400 Bad Request\r\nContent-Type: text/plain; charset=utf-8\r\n"
        "Connection: close\r\nContent-Length: " +
        std::to_string(body.size()) + "\r\n\r\n" + body;
    asio::async_write(stream_, asio::buffer(answer_),
                      [self = shared_from_this()](beast::error_code, std::size_t) {
                        beast::error_code ignored_too;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored_too);
                      });
  }

  beast::tcp_stream stream_;
  std::shared_ptr<ServerContext> context_;
  asio::ssl::context& tls_;
  beast::flat_buffer buffer_;
  std::string answer_;
};

}  // namespace

struct WebServer::Impl {
  explicit Impl(WebServerOptions options)
      : context(std::make_shared<ServerContext>(std::move(options))) {}

  void Listen();
  void AcceptNext();
  void CloseAll(bool force);

  asio::io_context io{1};
  std::shared_ptr<ServerContext> context;
  std::optional<asio::ssl::context> tls;  // set when the server is HTTPS only
  std::optional<tcp::acceptor> acceptor;
  std::thread thread;
  std::uint16_t port = 0;
  bool running = false;
};

void WebServer::Impl::Listen() {
  const WebServerOptions& options = context->options();
  boost::system::error_code error;
  const auto address = asio::ip::make_address(options.bind_address, error);
  if (error) ThrowListenError(options, "not an IP address", "give e.g. 127.0.0.1 or 0.0.0.0");
  const tcp::endpoint endpoint(address, options.port);
  acceptor.emplace(io);
  if (acceptor->open(endpoint.protocol(), error)) {
    ThrowListenError(options, error.message(), "check the address family");
  }
  acceptor->set_option(asio::socket_base::reuse_address(true), error);
  if (acceptor->bind(endpoint, error)) {
    ThrowListenError(options, error.message(), "choose another port or address");
  }
  if (acceptor->listen(asio::socket_base::max_listen_connections, error)) {
    ThrowListenError(options, error.message(), "choose another port");
  }
  port = acceptor->local_endpoint().port();
}

void WebServer::Impl::AcceptNext() {
  acceptor->async_accept([this](boost::system::error_code error, tcp::socket socket) {
    if (error == asio::error::operation_aborted || !acceptor->is_open()) return;
    if (error) {
      logging::Get("web")->warn("accept failed on port {}: {}", port, error.message());
    } else {
      socket.set_option(tcp::no_delay(true), error);
      if (tls) {
        std::make_shared<TlsDetector>(std::move(socket), context, *tls)->Start();
      } else {
        std::make_shared<HttpSession<PlainStream>>(PlainStream(std::move(socket)), context,
                                                   beast::flat_buffer())
            ->Start();
      }
    }
    AcceptNext();
  });
}

void WebServer::Impl::CloseAll(bool force) {
  asio::post(io, [this, force]() {
    boost::system::error_code ignored;
    if (acceptor) acceptor->close(ignored);
    for (const auto& session : context->LiveSessions()) {
      if (force) {
        session->ForceClose();
      } else {
        session->Close("server stopping");
      }
    }
  });
}

WebServer::WebServer(WebServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}

WebServer::~WebServer() { Stop(); }

void WebServer::HandleHttp(std::string path,
                           std::function<HttpResponse(const HttpRequest&)> handler,
                           RouteAccess access) {
  if (impl_->running) throw std::logic_error("WebServer::HandleHttp after Start()");
  impl_->context->http_routes()[std::move(path)] = HttpRoute{std::move(handler), access};
}

void WebServer::HandleWebSocket(std::string path, WebSocketHandlers handlers) {
  if (impl_->running) throw std::logic_error("WebServer::HandleWebSocket after Start()");
  impl_->context->websocket_routes()[std::move(path)] = std::move(handlers);
}

void WebServer::Start() {
  if (impl_->running) return;
  if (impl_->context->options().tls) impl_->tls.emplace(LoadTls(*impl_->context->options().tls));
  impl_->Listen();
  impl_->running = true;
  impl_->AcceptNext();
  impl_->thread = std::thread([this]() {
    app::LeaveRealtimeClass();  // pages never hold a core the control path may need
    impl_->io.run();
  });
}

void WebServer::Stop() {
  if (!impl_ || !impl_->running) return;
  impl_->CloseAll(false);
  if (!WaitForNoClients(*impl_->context, kCloseGrace)) {
    impl_->CloseAll(true);
    WaitForNoClients(*impl_->context, kCloseGrace);
  }
  impl_->io.stop();
  impl_->thread.join();
  impl_->running = false;
}

std::uint16_t WebServer::port() const { return impl_->port; }

std::size_t WebServer::client_count() const { return impl_->context->ClientCount(); }

}  // namespace handpick::web
