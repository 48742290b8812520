#include "operator_station/console/console_service.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "operator_station/console/console_page.h"
#include "shared/app/thread_priority.h"
#include "shared/dds/wall_clock.h"
#include "shared/logging/logging.h"
#include "shared/wire/sample_json.h"

namespace handpick::console {
namespace {

using nlohmann::json;

constexpr std::int64_t kPlotOverlapUs = 1'000'000;  // each snapshot repeats the last second

web::WebServerOptions ServerOptions(const ConsoleOptions& options) {
  web::WebServerOptions server;
  server.bind_address = options.bind_address;
  server.port = options.port;
  server.max_queued_bytes_per_client = 1u << 20;  // ~2 s of snapshots: a stalled page drops
  server.server_name = options.read_only ? "handpick-dashboard" : "handpick-console";
  server.access = options.access;
  server.tls = options.tls;
  return server;
}

}  // namespace

ConsoleService::ConsoleService(const dds::Participant& participant, ConsoleOptions options,
                               CommandSink sink)
    : options_(std::move(options)),
      sink_(std::move(sink)),
      page_(ConsolePage(options_.read_only)),
      server_(ServerOptions(options_)),
      feed_(participant, options_.robot_id, options_.watcher) {
  try {
    video_ = std::make_unique<VideoRelay>(participant, options_.robot_id);
  } catch (const std::exception& e) {
    // A monitor identity under DDS Security may not publish: the pages get no video, not no page.
    logging::Get("console")->warn("camera video off: {}", e.what());
  }
  server_.HandleHttp("/", [this](const web::HttpRequest&) { return ServePage(); });
  server_.HandleHttp(
      "/state", [this](const web::HttpRequest&) { return ServeState(); },
      web::RouteAccess::kTokenRequired);
  web::WebSocketHandlers handlers;
  handlers.on_open = [this](const web::ClientPtr& client) { OnOpen(client); };
  handlers.on_close = [this](const web::ClientPtr& client) { OnClose(client); };
  handlers.on_text = [this](const web::ClientPtr& client, std::string_view text) {
    OnText(client, text);
  };
  handlers.on_binary = [this](const web::ClientPtr& client, std::string_view) {
    client->SendText(ReplyJson(0, {false, "binary messages are not understood; send JSON text"}));
  };
  server_.HandleWebSocket("/ws", std::move(handlers));
}

ConsoleService::~ConsoleService() { Stop(); }

void ConsoleService::Start() {
  server_.Start();
  push_thread_ = std::thread(&ConsoleService::PushLoop, this);
  logging::Get("console")->info("{} for robot '{}' at {}://{}:{}/{}{}", options_.title,
                                options_.robot_id, options_.tls ? "https" : "http",
                                options_.bind_address, server_.port(),
                                options_.read_only ? " (read-only)" : "",
                                options_.access.token.empty() ? "" : " (with the session token)");
}

void ConsoleService::Stop() {
  {
    std::lock_guard lock(wake_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (push_thread_.joinable()) push_thread_.join();
  server_.Stop();
}

std::uint16_t ConsoleService::port() const { return server_.port(); }

ConsoleCounters ConsoleService::counters() const {
  ConsoleCounters c;
  c.snapshots = snapshots_;
  c.messages_sent = messages_sent_;
  c.messages_dropped = messages_dropped_;
  c.bytes_sent = bytes_sent_;
  c.commands_accepted = commands_accepted_;
  c.commands_refused = commands_refused_;
  std::lock_guard lock(clients_mutex_);
  c.clients = clients_.size();
  return c;
}

void ConsoleService::PushLoop() {
  app::LeaveRealtimeClass();  // the pages' 10 Hz snapshots yield to the control path
  const auto period = std::chrono::microseconds(
      static_cast<std::int64_t>(1e6 / std::clamp(options_.push_rate_hz, 1.0, 100.0)));
  auto next = std::chrono::steady_clock::now();
  std::unique_lock lock(wake_mutex_);
  while (!stopping_) {
    next += period;
    if (wake_.wait_until(lock, next, [this] { return stopping_; })) break;
    lock.unlock();
    Broadcast(dds::WallClockMicros());
    lock.lock();
    // After a stall, resume the rhythm from now instead of bursting to catch up.
    next = std::max(next, std::chrono::steady_clock::now() - period);
  }
}

void ConsoleService::Broadcast(std::int64_t now_us) {
  std::string text;
  {
    std::lock_guard lock(state_mutex_);
    feed_.Poll(state_, now_us);
    {
      std::lock_guard clients(clients_mutex_);
      if (clients_.empty()) return;  // keep the model current, build nothing
    }
    text = wire::ToJsonLine(SnapshotLocked(now_us, state_.newest_plot_us() - kPlotOverlapUs));
  }
  ++snapshots_;
  std::lock_guard lock(clients_mutex_);
  for (const web::ClientPtr& client : clients_) {
    if (client->SendText(text)) {
      ++messages_sent_;
      bytes_sent_ += text.size();
    } else {
      ++messages_dropped_;
    }
  }
}

std::string ConsoleService::HelloJson() {
  json hello = {{"type", "hello"},
                {"read_only", options_.read_only},
                {"title", options_.title},
                {"robot_id", options_.robot_id},
                {"push_rate_hz", options_.push_rate_hz},
                {"geometry", ToJson(options_.geometry)},
                {"video", {{"ice_servers", options_.ice_servers}}}};
  std::lock_guard lock(state_mutex_);
  hello["plot"] = state_.PlotHistory();
  return wire::ToJsonLine(hello);
}

void ConsoleService::OnOpen(const web::ClientPtr& client) {
  client->SendText(HelloJson());
  std::lock_guard lock(clients_mutex_);
  clients_.push_back(client);
}

void ConsoleService::OnClose(const web::ClientPtr& client) {
  if (video_) video_->OnPageClosed(client);
  std::lock_guard lock(clients_mutex_);
  std::erase(clients_, client);
}

void ConsoleService::OnText(const web::ClientPtr& client, std::string_view text) {
  if (auto video = ParseVideoMessage(text)) {
    if (auto* error = std::get_if<std::string>(&*video)) {
      client->SendText(
          VideoJsonForPage(handpick_SIGNAL_LEAVE, "video message refused: " + *error, 0));
    } else if (!video_) {
      client->SendText(VideoJsonForPage(handpick_SIGNAL_LEAVE, "this server has no video", 0));
    } else {
      video_->OnPageMessage(client, std::get<VideoMessage>(*video));
    }
    return;
  }
  auto parsed = ParseConsoleCommand(text);
  if (auto* error = std::get_if<std::string>(&parsed)) {
    ++commands_refused_;
    client->SendText(ReplyJson(0, {false, "command refused: " + *error}));
    return;
  }
  const ConsoleCommand& command = std::get<ConsoleCommand>(parsed);
  const CommandReply reply = Handle(command);
  ++(reply.accepted ? commands_accepted_ : commands_refused_);
  logging::Get("console")->log(reply.accepted ? spdlog::level::info : spdlog::level::warn,
                               "command '{}' from {}: {}", command.name, client->remote_address(),
                               reply.text);
  client->SendText(ReplyJson(command.id, reply));
}

CommandReply ConsoleService::Handle(const ConsoleCommand& command) {
  if (options_.read_only) {
    return {false, "read-only dashboard: commands are refused; use the operator console"};
  }
  if (!sink_) return {false, "this console has no command path"};
  return sink_(command);
}

web::HttpResponse ConsoleService::ServePage() const {
  web::HttpResponse response;
  response.content_type = "text/html; charset=utf-8";
  response.body = page_;
  // Nothing but this server: the page may not load anything from anywhere else.
  response.headers = {{"Content-Security-Policy",
                       "default-src 'self'; connect-src 'self'; img-src 'self' data:; "
                       "style-src 'self' 'unsafe-inline'; script-src 'self' 'unsafe-inline'"},
                      {"Cache-Control", "no-store"}};
  return response;
}

web::HttpResponse ConsoleService::ServeState() {
  const std::int64_t now_us = dds::WallClockMicros();
  web::HttpResponse response;
  response.content_type = "application/json";
  std::lock_guard lock(state_mutex_);
  // No plot points: their times are the robot's clock, which may be hours off this one's.
  response.body = wire::ToJsonLine(SnapshotLocked(now_us, INT64_MAX));
  return response;
}

nlohmann::json ConsoleService::SnapshotLocked(std::int64_t now_us,
                                              std::int64_t plot_since_us) const {
  nlohmann::json snapshot = state_.Snapshot(now_us, plot_since_us);
  if (options_.source_state) snapshot["hand"]["source"] = options_.source_state();
  return snapshot;
}

}  // namespace handpick::console
