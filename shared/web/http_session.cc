#include "shared/web/http_session.h"

#include <boost/beast/websocket.hpp>
#include <chrono>
#include <exception>
#include <type_traits>

#include "shared/logging/logging.h"

namespace handpick::web {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using namespace std::chrono_literals;

constexpr std::uint64_t kMaxRequestBodyBytes = 1u << 20;
constexpr auto kRequestTimeout = 30s;
constexpr auto kTlsShutdownTimeout = 5s;

template <class NextLayer>
constexpr bool kIsTls = std::is_same_v<NextLayer, TlsStream>;

std::string EndpointText(const boost::asio::ip::tcp::socket& socket, bool with_port) {
  beast::error_code error;
  const auto endpoint = socket.remote_endpoint(error);
  if (error) return "unknown";
  const std::string address = endpoint.address().to_string();
  return with_port ? address + ":" + std::to_string(endpoint.port()) : address;
}

HttpResponse TextResponse(int status, std::string body) {
  HttpResponse response;
  response.status = status;
  response.body = std::move(body);
  return response;
}

std::string_view PathOf(std::string_view target) { return target.substr(0, target.find('?')); }

std::string_view QueryOf(std::string_view target) {
  const std::size_t question = target.find('?');
  return question == std::string_view::npos ? std::string_view() : target.substr(question + 1);
}

// True when the comma-separated Sec-WebSocket-Protocol offer contains `wanted`.
bool OffersSubprotocol(std::string_view offer, std::string_view wanted) {
  while (!offer.empty()) {
    const std::size_t comma = offer.find(',');
    std::string_view item = offer.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == wanted) return true;
    if (comma == std::string_view::npos) break;
    offer.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

template <class NextLayer>
HttpSession<NextLayer>::HttpSession(NextLayer stream, std::shared_ptr<ServerContext> context,
                                    beast::flat_buffer buffer)
    : stream_(std::move(stream)),
      context_(std::move(context)),
      remote_address_(EndpointText(beast::get_lowest_layer(stream_).socket(), true)),
      remote_ip_(EndpointText(beast::get_lowest_layer(stream_).socket(), false)),
      buffer_(std::move(buffer)),
      refusal_timer_(stream_.get_executor()) {}

template <class NextLayer>
void HttpSession<NextLayer>::Start() {
  if constexpr (kIsTls<NextLayer>) {
    beast::get_lowest_layer(stream_).expires_after(kRequestTimeout);
    // `used = 0`: Boost 1.81 checks this handler against void(error_code) although it calls
    // it with (error_code, bytes used).
    stream_.async_handshake(
        boost::asio::ssl::stream_base::server, buffer_.data(),
        [self = this->shared_from_this()](beast::error_code error, std::size_t used = 0) {
          if (error) {
            logging::Get("web")->debug("TLS handshake with {} failed: {}", self->remote_address_,
                                       error.message());
            return;
          }
          self->buffer_.consume(used);
          self->ReadRequest();
        });
  } else {
    ReadRequest();
  }
}

template <class NextLayer>
void HttpSession<NextLayer>::ReadRequest() {
  parser_.emplace();
  parser_->body_limit(kMaxRequestBodyBytes);
  beast::get_lowest_layer(stream_).expires_after(kRequestTimeout);
  http::async_read(stream_, buffer_, *parser_,
                   [self = this->shared_from_this()](beast::error_code error, std::size_t) {
                     self->OnRead(error);
                   });
}

template <class NextLayer>
RequestIdentity HttpSession<NextLayer>::IdentityOf(const Request& request) const {
  return {.host = request[http::field::host],
          .origin = request[http::field::origin],
          .query = QueryOf(request.target()),
          .tls = kIsTls<NextLayer>};
}

template <class NextLayer>
void HttpSession<NextLayer>::OnRead(beast::error_code error) {
  if (error) {
    Shutdown();
    return;
  }
  Request request = parser_->release();
  const AccessPolicy& policy = context_->options().access;
  const std::string path(PathOf(request.target()));
  if (websocket::is_upgrade(request)) {
    Upgrade(std::move(request));
    return;
  }
  const auto route = context_->http_routes().find(path);
  if (route != context_->http_routes().end() &&
      route->second.access == RouteAccess::kTokenRequired) {
    const AccessVerdict verdict = CheckToken(policy, IdentityOf(request));
    if (!verdict.allowed) {
      Refuse(std::move(request), verdict);
      return;
    }
  }
  HttpResponse response = Dispatch(request);
  Respond(request, std::move(response));
}

template <class NextLayer>
void HttpSession<NextLayer>::Upgrade(Request request) {
  const std::string path(PathOf(request.target()));
  const auto route = context_->websocket_routes().find(path);
  if (route == context_->websocket_routes().end()) {
    Respond(request, TextResponse(404, "no WebSocket endpoint at " + path + "\n"));
    return;
  }
  const WebSocketHandlers& handlers = route->second;
  if (!handlers.subprotocol.empty() &&
      !OffersSubprotocol(request[http::field::sec_websocket_protocol], handlers.subprotocol)) {
    Respond(request,
            TextResponse(400, "the WebSocket endpoint " + path + " requires the subprotocol " +
                                  handlers.subprotocol + " (send it in Sec-WebSocket-Protocol)\n"));
    return;
  }
  const AccessPolicy& policy = context_->options().access;
  AccessVerdict verdict = CheckOrigin(policy, IdentityOf(request));
  if (verdict.allowed) verdict = CheckToken(policy, IdentityOf(request));
  if (!verdict.allowed) {
    Refuse(std::move(request), verdict);
    return;
  }
  std::make_shared<WebSocketSession<NextLayer>>(std::move(stream_), context_, handlers,
                                                remote_address_)
      ->Accept(std::move(request));
}

template <class NextLayer>
void HttpSession<NextLayer>::Refuse(Request request, const AccessVerdict& verdict) {
  const FailureThrottle::Decision decision =
      context_->throttle().RecordFailure(remote_ip_, FailureThrottle::Clock::now());
  if (decision.log) {
    logging::Get("web")->warn(
        "refused {} {} from {}: {}{}", std::string(request.method_string()),
        std::string(PathOf(request.target())), remote_address_, verdict.reason,
        decision.suppressed > 0
            ? " (" + std::to_string(decision.suppressed) + " more refusals unlogged before)"
            : std::string());
  }
  HttpResponse response = TextResponse(verdict.status, verdict.reason + "\n");
  if (decision.delay == std::chrono::milliseconds::zero()) {
    Respond(request, std::move(response), true);
    return;
  }
  refusal_timer_.expires_after(decision.delay);
  refusal_timer_.async_wait([self = this->shared_from_this(), request = std::move(request),
                             response = std::move(response)](beast::error_code error) mutable {
    if (!error) self->Respond(request, std::move(response), true);
  });
}

template <class NextLayer>
HttpResponse HttpSession<NextLayer>::Dispatch(const Request& request) {
  const std::string_view target = request.target();
  HttpRequest view{.method = std::string(request.method_string()),
                   .path = std::string(PathOf(target)),
                   .query = std::string(QueryOf(target)),
                   .body = request.body(),
                   .remote_address = remote_address_};
  const auto route = context_->http_routes().find(view.path);
  if (route == context_->http_routes().end()) {
    return TextResponse(404, "nothing at " + view.path + "\n");
  }
  try {
    return route->second.handler(view);
  } catch (const std::exception& error) {
    logging::Get("web")->error("handler for {} {} failed: {}", view.method, view.path,
                               error.what());
    return TextResponse(500,
                        "internal error while answering " + view.path + ": " + error.what() + "\n");
  }
}

template <class NextLayer>
void HttpSession<NextLayer>::Respond(const Request& request, HttpResponse response, bool close) {
  response_ = {};
  response_.version(request.version());
  response_.result(static_cast<unsigned>(response.status));
  response_.set(http::field::server, context_->options().server_name);
  response_.set(http::field::content_type, response.content_type);
  for (auto& [name, value] : response.headers) response_.set(name, value);
  response_.body() = std::move(response.body);
  response_.keep_alive(request.keep_alive() && !close);
  response_.prepare_payload();
  const bool keep_alive = response_.keep_alive();
  http::async_write(
      stream_, response_,
      [self = this->shared_from_this(), keep_alive](beast::error_code error, std::size_t) {
        self->OnWrite(keep_alive, error);
      });
}

template <class NextLayer>
void HttpSession<NextLayer>::OnWrite(bool keep_alive, beast::error_code error) {
  if (error || !keep_alive) {
    Shutdown();
    return;
  }
  ReadRequest();
}

template <class NextLayer>
void HttpSession<NextLayer>::Shutdown() {
  beast::error_code ignored;
  if constexpr (kIsTls<NextLayer>) {
    beast::get_lowest_layer(stream_).expires_after(kTlsShutdownTimeout);
    stream_.async_shutdown([self = this->shared_from_this()](beast::error_code) {
      beast::error_code ignored_too;
      beast::get_lowest_layer(self->stream_)
          .socket()
          .shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored_too);
    });
  } else {
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
  }
}

template class HttpSession<PlainStream>;
template class HttpSession<TlsStream>;

}  // namespace handpick::web
