#include "shared/web/websocket_session.h"

#include <boost/asio/post.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <chrono>

#include "shared/logging/logging.h"
#include "shared/web/client_handle.h"

namespace handpick::web {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using namespace std::chrono_literals;

constexpr std::size_t kMaxIncomingMessageBytes = 4u << 20;
// A client that sends nothing (not even a pong to our pings) for this long is dropped.
constexpr auto kIdleTimeout = 30s;

websocket::stream_base::timeout ServerTimeouts() {
  auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeouts.idle_timeout = kIdleTimeout;
  timeouts.keep_alive_pings = true;
  return timeouts;
}

}  // namespace

template <class NextLayer>
WebSocketSession<NextLayer>::WebSocketSession(NextLayer stream,
                                              std::shared_ptr<ServerContext> context,
                                              const WebSocketHandlers& handlers,
                                              std::string remote_address)
    : ws_(std::move(stream)),
      context_(std::move(context)),
      handlers_(handlers),
      remote_address_(std::move(remote_address)),
      id_(context_->NextClientId()) {}

template <class NextLayer>
void WebSocketSession<NextLayer>::Accept(http::request<http::string_body> request) {
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(ServerTimeouts());
  ws_.read_message_max(kMaxIncomingMessageBytes);
  ws_.set_option(websocket::stream_base::decorator(
      [name = context_->options().server_name,
       protocol = handlers_.subprotocol](websocket::response_type& response) {
        response.set(http::field::server, name);
        if (!protocol.empty()) response.set(http::field::sec_websocket_protocol, protocol);
      }));
  ws_.async_accept(request, [self = this->shared_from_this()](beast::error_code error) {
    self->OnAccept(error);
  });
}

template <class NextLayer>
void WebSocketSession<NextLayer>::OnAccept(beast::error_code error) {
  if (error) {
    logging::Get("web")->debug("websocket handshake with {} failed: {}", remote_address_,
                               error.message());
    return;
  }
  context_->Register(id_, this->shared_from_this());
  client_ = std::make_shared<ClientHandle>(this->weak_from_this(), id_, remote_address_);
  accepting_sends_ = true;
  if (handlers_.on_open) handlers_.on_open(client_);
  ReadNext();
}

template <class NextLayer>
void WebSocketSession<NextLayer>::ReadNext() {
  ws_.async_read(read_buffer_, [self = this->shared_from_this()](
                                   beast::error_code error, std::size_t) { self->OnRead(error); });
}

template <class NextLayer>
void WebSocketSession<NextLayer>::OnRead(beast::error_code error) {
  if (error) {
    if (error != websocket::error::closed && error != boost::asio::error::operation_aborted) {
      logging::Get("web")->debug("client {} ({}) disconnected: {}", id_, remote_address_,
                                 error.message());
    }
    Finish();
    return;
  }
  const auto data = read_buffer_.cdata();
  const std::string_view message(static_cast<const char*>(data.data()), data.size());
  if (ws_.got_text()) {
    if (handlers_.on_text) handlers_.on_text(client_, message);
  } else if (handlers_.on_binary) {
    handlers_.on_binary(client_, message);
  }
  read_buffer_.consume(read_buffer_.size());
  if (!finished_) ReadNext();
}

template <class NextLayer>
bool WebSocketSession<NextLayer>::ReserveQueueSpace(std::size_t size) {
  const std::size_t limit = context_->options().max_queued_bytes_per_client;
  std::size_t queued = queued_bytes_.load();
  do {
    if (queued + size > limit) return false;
  } while (!queued_bytes_.compare_exchange_weak(queued, queued + size));
  return true;
}

template <class NextLayer>
bool WebSocketSession<NextLayer>::Enqueue(std::string bytes, bool binary) {
  if (!accepting_sends_.load() || !ReserveQueueSpace(bytes.size())) return false;
  boost::asio::post(ws_.get_executor(), [self = this->shared_from_this(),
                                         message = Outgoing{std::move(bytes), binary}]() {
    self->PushOutgoing(std::move(message));
  });
  return true;
}

template <class NextLayer>
void WebSocketSession<NextLayer>::PushOutgoing(Outgoing message) {
  if (finished_ || closing_) {
    queued_bytes_ -= message.bytes.size();
    return;
  }
  queue_.push_back(std::move(message));
  if (!writing_) WriteNext();
}

template <class NextLayer>
void WebSocketSession<NextLayer>::WriteNext() {
  if (queue_.empty()) {
    if (close_requested_ && !closing_ && !finished_) {
      closing_ = true;
      ws_.async_close(websocket::close_reason(websocket::close_code::normal, close_reason_),
                      [self = this->shared_from_this()](beast::error_code) {});
    }
    return;
  }
  writing_ = true;
  ws_.binary(queue_.front().binary);
  ws_.async_write(boost::asio::buffer(queue_.front().bytes),
                  [self = this->shared_from_this()](beast::error_code error, std::size_t) {
                    self->OnWrite(error);
                  });
}

template <class NextLayer>
void WebSocketSession<NextLayer>::OnWrite(beast::error_code error) {
  writing_ = false;
  queued_bytes_ -= queue_.front().bytes.size();
  queue_.pop_front();
  if (error) {
    Finish();
    return;
  }
  WriteNext();
}

template <class NextLayer>
void WebSocketSession<NextLayer>::Close(std::string_view reason) {
  accepting_sends_ = false;
  boost::asio::post(ws_.get_executor(),
                    [self = this->shared_from_this(), reason = std::string(reason)]() {
                      if (self->close_requested_ || self->finished_) return;
                      self->close_requested_ = true;
                      self->close_reason_ = reason;
                      if (!self->writing_) self->WriteNext();
                    });
}

template <class NextLayer>
void WebSocketSession<NextLayer>::ForceClose() {
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both,
                                                 ignored);
  beast::get_lowest_layer(ws_).close();
}

template <class NextLayer>
void WebSocketSession<NextLayer>::Finish() {
  if (finished_) return;
  finished_ = true;
  accepting_sends_ = false;
  const std::size_t in_flight = writing_ ? 1 : 0;  // OnWrite accounts for the write in flight
  for (std::size_t i = in_flight; i < queue_.size(); ++i) queued_bytes_ -= queue_[i].bytes.size();
  queue_.resize(in_flight);
  context_->Unregister(id_);
  if (handlers_.on_close && client_) handlers_.on_close(client_);
}

template class WebSocketSession<PlainStream>;
template class WebSocketSession<TlsStream>;

}  // namespace handpick::web
