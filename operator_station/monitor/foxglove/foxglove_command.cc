#include "operator_station/monitor/foxglove/foxglove_command.h"

#include <chrono>

#include "operator_station/monitor/foxglove/foxglove_bridge.h"
#include "shared/config/config_loader.h"
#include "shared/logging/logging.h"
#include "shared/telemetry/telemetry_tap.h"
#include "shared/web/access_setup.h"
#include "shared/web/web_server.h"

namespace handpick::foxglove_bridge {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kPollSlice = 100ms;

std::int64_t SecondsToNanos(double seconds) { return static_cast<std::int64_t>(seconds * 1e9); }

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

telemetry::TapOptions MakeTapOptions(const FoxgloveOptions& options,
                                     const kinematics::ArmModel& arm) {
  telemetry::TapOptions tap;
  tap.robot_id = options.robot_id;
  tap.reader_qos = options.reader_qos;
  tap.arm = arm;
  return tap;
}

// Logs clients, channels and rates since the previous line.
class StatusLine {
 public:
  explicit StatusLine(double interval_s)
      : interval_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(interval_s))) {}

  void MaybeLog(const FoxgloveBridge& bridge) {
    const auto now = Clock::now();
    if (now - last_time_ < interval_) return;
    const BridgeCounters counters = bridge.counters();
    const double seconds = std::chrono::duration<double>(now - last_time_).count();
    logging::Get("foxglove")
        ->info("{} clients, {} channels, {:.0f} msg/s in, {:.0f} msg/s out, {} dropped in total",
               counters.clients, counters.channels,
               (counters.messages_in - last_.messages_in) / seconds,
               (counters.frames_sent - last_.frames_sent) / seconds, counters.frames_dropped);
    last_ = counters;
    last_time_ = now;
  }

 private:
  const Clock::duration interval_;
  Clock::time_point last_time_ = Clock::now();
  BridgeCounters last_{};
};

}  // namespace

int RunFoxglove(const dds::Participant& participant, const FoxgloveOptions& options,
                std::ostream& out) {
  const auto robot_config = config::LoadRobotConfig(options.robot_config);
  const kinematics::ArmModel arm = kinematics::ArmModel::FromConfig(robot_config.arm());
  FoxgloveBridge bridge(BridgeOptions{.server_name = "handpick", .arm = arm});
  web::AccessSettings settings = options.access;
  settings.bind_address = options.bind_address;
  settings.allow_missing_origin = true;  // Foxglove's desktop app and Node.js clients
  const web::PreparedAccess access = web::PrepareAccess(settings);
  web::WebServer server(
      web::WebServerOptions{.bind_address = options.bind_address,
                            .port = options.port,
                            .max_queued_bytes_per_client = options.max_queued_bytes_per_client,
                            .server_name = "handpick-monitor foxglove",
                            .access = access.policy,
                            .tls = access.tls});
  server.HandleWebSocket("/", bridge.Handlers());
  telemetry::TelemetryTap tap(
      participant, MakeTapOptions(options, arm), [&](const telemetry::TapMessage& message) {
        bridge.Publish(message.channel, message.robot_id, message.spec.descriptor,
                       message.log_time_ns, message.data);
      });
  server.Start();
  const std::vector<std::string> urls =
      web::OpenUrls(access, options.bind_address, server.port(), web::UrlKind::kWebSocket);
  web::AnnounceUrls(out, "foxglove", urls, access);
  logging::Get("foxglove")
      ->info(
          "serving foxglove.websocket.v1 (open it in Foxglove: Open connection -> Foxglove "
          "WebSocket, with the URL above)");
  StatusLine status(options.status_interval_s);
  while (!options.stop_requested()) {
    const dds::Status polled = tap.Poll(kPollSlice);
    if (!polled.ok()) {
      logging::Get("foxglove")->error("reading DDS failed: {}", polled.ToString());
      return 1;
    }
    bridge.ExpireSilentRobots(WallNowNs(), SecondsToNanos(options.robot_timeout_s));
    status.MaybeLog(bridge);
  }
  return 0;
}

}  // namespace handpick::foxglove_bridge
