#include "shared/web/http_session.h"

#include <boost/beast/websocket.hpp>
#include <chrono>
#include <exception>

#include "shared/logging/logging.h"
#include "shared/web/websocket_session.h"

namespace handpick::web {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using namespace std::chrono_literals;

constexpr std::uint64_t kMaxRequestBodyBytes = 1u << 20;
constexpr auto kRequestTimeout = 30s;

std::string EndpointText(const boost::asio::ip::tcp::socket& socket) {
  beast::error_code error;
  const auto endpoint = socket.remote_endpoint(error);
  if (error) return "unknown";
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

HttpResponse TextResponse(int status, std::string body) {
  HttpResponse response;
  response.status = status;
  response.body = std::move(body);
  return response;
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

HttpSession::HttpSession(boost::asio::ip::tcp::socket socket,
                         std::shared_ptr<ServerContext> context)
    : stream_(std::move(socket)),
      context_(std::move(context)),
      remote_address_(EndpointText(stream_.socket())) {}

void HttpSession::Start() { ReadRequest(); }

void HttpSession::ReadRequest() {
  parser_.emplace();
  parser_->body_limit(kMaxRequestBodyBytes);
  stream_.expires_after(kRequestTimeout);
  http::async_read(
      stream_, buffer_, *parser_,
      [self = shared_from_this()](beast::error_code error, std::size_t) { self->OnRead(error); });
}

void HttpSession::OnRead(beast::error_code error) {
  if (error) {
    beast::error_code ignored;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    return;
  }
  Request request = parser_->release();
  if (websocket::is_upgrade(request)) {
    Upgrade(std::move(request));
    return;
  }
  HttpResponse response = Dispatch(request);
  Respond(request, std::move(response));
}

void HttpSession::Upgrade(Request request) {
  const std::string path(request.target().substr(0, request.target().find('?')));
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
  std::make_shared<WebSocketSession>(std::move(stream_), context_, handlers, remote_address_)
      ->Accept(std::move(request));
}

HttpResponse HttpSession::Dispatch(const Request& request) const {
  const std::string_view target = request.target();
  const std::size_t question = target.find('?');
  HttpRequest view{.method = std::string(request.method_string()),
                   .path = std::string(target.substr(0, question)),
                   .query = question == std::string_view::npos
                                ? std::string()
                                : std::string(target.substr(question + 1)),
                   .body = request.body(),
                   .remote_address = remote_address_};
  const auto route = context_->http_routes().find(view.path);
  if (route == context_->http_routes().end()) {
    return TextResponse(404, "nothing at " + view.path + "\n");
  }
  try {
    return route->second(view);
  } catch (const std::exception& error) {
    logging::Get("web")->error("handler for {} {} failed: {}", view.method, view.path,
                               error.what());
    return TextResponse(500,
                        "internal error while answering " + view.path + ": " + error.what() + "\n");
  }
}

void HttpSession::Respond(const Request& request, HttpResponse response) {
  response_ = {};
  response_.version(request.version());
  response_.result(static_cast<unsigned>(response.status));
  response_.set(http::field::server, context_->options().server_name);
  response_.set(http::field::content_type, response.content_type);
  for (auto& [name, value] : response.headers) response_.set(name, value);
  response_.body() = std::move(response.body);
  response_.keep_alive(request.keep_alive());
  response_.prepare_payload();
  const bool keep_alive = response_.keep_alive();
  http::async_write(stream_, response_,
                    [self = shared_from_this(), keep_alive](beast::error_code error, std::size_t) {
                      self->OnWrite(keep_alive, error);
                    });
}

void HttpSession::OnWrite(bool keep_alive, beast::error_code error) {
  if (error || !keep_alive) {
    beast::error_code ignored;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    return;
  }
  ReadRequest();
}

}  // namespace handpick::web
