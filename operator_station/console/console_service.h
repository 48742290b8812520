// The console served over HTTP(S) and a WebSocket: GET / is the page (public: it holds no data),
// GET /state one snapshot as JSON, /ws streams "hello" (geometry, the last minute of plots) and
// then a "state" snapshot push_rate_hz times a second, and takes "command" messages and the
// camera video's "video" signalling (relayed to the camera over DDS by VideoRelay, on the
// read-only dashboard too: the video is send-only, watching it commands nothing). /state and
// /ws follow options.access (Origin, Host, token). Its own thread reads DDS and builds one
// snapshot for every page; the web server's thread only queues and parses.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "operator_station/console/console_command.h"
#include "operator_station/console/console_feed.h"
#include "operator_station/console/console_options.h"
#include "operator_station/console/console_state.h"
#include "operator_station/console/video_relay.h"
#include "shared/dds/participant.h"
#include "shared/web/web_server.h"

namespace handpick::console {

// Takes a page's command on the web server's thread; must not block (queue it and return).
using CommandSink = std::function<CommandReply(const ConsoleCommand&)>;

// What the console did so far, for logs and the load measurement.
struct ConsoleCounters {
  std::uint64_t snapshots = 0;         // snapshots built (one per period with pages open)
  std::uint64_t messages_sent = 0;     // snapshots queued to pages
  std::uint64_t messages_dropped = 0;  // not queued: the page was over its queue limit
  std::uint64_t bytes_sent = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;  // malformed, unknown, or sent to a read-only dashboard
  std::size_t clients = 0;
};

class ConsoleService {
 public:
  // `sink` receives the commands; read-only consoles refuse every command and ignore it.
  ConsoleService(const dds::Participant& participant, ConsoleOptions options, CommandSink sink);
  ~ConsoleService();
  ConsoleService(const ConsoleService&) = delete;
  ConsoleService& operator=(const ConsoleService&) = delete;

  // Binds and starts serving; throws std::runtime_error when the address cannot be bound.
  void Start();
  void Stop();
  std::uint16_t port() const;
  ConsoleCounters counters() const;

 private:
  void PushLoop();
  void Broadcast(std::int64_t now_us);
  void OnOpen(const web::ClientPtr& client);
  void OnClose(const web::ClientPtr& client);
  void OnText(const web::ClientPtr& client, std::string_view text);
  CommandReply Handle(const ConsoleCommand& command);
  std::string HelloJson();
  web::HttpResponse ServePage() const;
  web::HttpResponse ServeState();
  // The model's snapshot with what only the station knows (its source state); state_mutex_ held.
  nlohmann::json SnapshotLocked(std::int64_t now_us, std::int64_t plot_since_us) const;

  ConsoleOptions options_;
  CommandSink sink_;
  std::string page_;  // rendered once: the read-only variant has no controls at all
  web::WebServer server_;

  std::mutex state_mutex_;  // the push thread and the web thread; never the hand thread
  ConsoleFeed feed_;
  ConsoleState state_;
  std::unique_ptr<VideoRelay> video_;  // null when DDS refused its endpoints (permissions)

  mutable std::mutex clients_mutex_;
  std::vector<web::ClientPtr> clients_;

  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread push_thread_;

  std::atomic<std::uint64_t> snapshots_{0};
  std::atomic<std::uint64_t> messages_sent_{0};
  std::atomic<std::uint64_t> messages_dropped_{0};
  std::atomic<std::uint64_t> bytes_sent_{0};
  std::atomic<std::uint64_t> commands_accepted_{0};
  std::atomic<std::uint64_t> commands_refused_{0};
};

}  // namespace handpick::console
