// Fan-out cost of the Foxglove live view in one process: FoxgloveBridge on a real WebServer,
// N Beast clients on loopback subscribed to one joint-state-sized channel. Reports the
// Publish() cost with N subscribers against the same call with none (baseline, same run), the
// rate each client receives, drops, and the added latency Publish() -> client read.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "handpick/telemetry/robot.pb.h"
#include "operator_station/monitor/foxglove/foxglove_bridge.h"
#include "shared/web/web_server.h"
#include "tests/support/web_test_client.h"

namespace handpick::foxglove_bridge {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
constexpr std::size_t kPayloadBytes = 300;  // about one serialized JointState
constexpr const char* kTopic = "/bench/joint_state";

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

void Publish(FoxgloveBridge& bridge, const char* topic, std::string& payload) {
  const std::int64_t now = NowNs();
  std::memcpy(payload.data(), &now, sizeof now);
  bridge.Publish(topic, "bench", telemetry::JointState::descriptor(), now, payload);
}

// One subscribed client reading in its own thread; latencies in microseconds.
struct Reader {
  std::unique_ptr<web::testing::WsTestClient> client;
  std::vector<double> latency_us;
  std::thread thread;
};

std::unique_ptr<web::testing::WsTestClient> Subscribe(std::uint16_t port) {
  auto client = std::make_unique<web::testing::WsTestClient>(port, "/", "foxglove.websocket.v1");
  client->Read();  // serverInfo
  const auto advertise = nlohmann::json::parse(client->Read().value_or("{}"));
  const int channel = advertise["channels"][0]["id"];
  client->SendText(
      nlohmann::json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}}
          .dump());
  return client;
}

void ReadAll(Reader& reader, int messages) {
  reader.latency_us.reserve(messages);
  while (static_cast<int>(reader.latency_us.size()) < messages) {
    const auto frame = reader.client->Read();
    if (!frame || frame->size() < 13 + sizeof(std::int64_t)) return;
    std::int64_t sent = 0;
    std::memcpy(&sent, frame->data() + 13, sizeof sent);
    reader.latency_us.push_back((NowNs() - sent) / 1e3);
  }
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(fraction * (values.size() - 1))];
}

double TimePublishes(FoxgloveBridge& bridge, const char* topic, int messages, double rate_hz) {
  std::string payload(kPayloadBytes, 'p');
  const auto period = std::chrono::duration<double>(rate_hz > 0 ? 1.0 / rate_hz : 0.0);
  double busy_ns = 0;
  const auto start = Clock::now();
  for (int i = 0; i < messages; ++i) {
    if (rate_hz > 0) std::this_thread::sleep_until(start + period * i);
    const auto before = Clock::now();
    Publish(bridge, topic, payload);
    busy_ns += std::chrono::duration<double, std::nano>(Clock::now() - before).count();
  }
  return busy_ns / messages;
}

int Run(int clients, int messages, double rate_hz) {
  FoxgloveBridge bridge(BridgeOptions{});
  web::WebServer server(web::WebServerOptions{});
  server.HandleWebSocket("/", bridge.Handlers());
  server.Start();
  std::string payload(kPayloadBytes, 'p');
  Publish(bridge, kTopic, payload);  // advertise the channel
  const double baseline_ns = TimePublishes(bridge, "/bench/unwatched", messages, rate_hz);
  std::vector<Reader> readers(static_cast<std::size_t>(clients));
  for (Reader& reader : readers) reader.client = Subscribe(server.port());
  std::this_thread::sleep_for(300ms);  // let the subscriptions land
  const auto start = Clock::now();
  for (Reader& reader : readers) reader.thread = std::thread([&] { ReadAll(reader, messages); });
  const double fanout_ns = TimePublishes(bridge, kTopic, messages, rate_hz);
  for (Reader& reader : readers) reader.thread.join();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> latencies;
  for (const Reader& reader : readers) {
    latencies.insert(latencies.end(), reader.latency_us.begin(), reader.latency_us.end());
  }
  const BridgeCounters counters = bridge.counters();
  fmt::print("clients {} messages {} payload {} B rate {}\n", clients, messages, kPayloadBytes,
             rate_hz > 0 ? fmt::format("{} Hz", rate_hz) : std::string("unpaced"));
  fmt::print("publish: {:.0f} ns/call with {} subscribers vs {:.0f} ns with none (ratio {:.1f})\n",
             fanout_ns, clients, baseline_ns, fanout_ns / baseline_ns);
  fmt::print("delivered {} of {} frames ({} dropped), {:.0f} msg/s per client\n", latencies.size(),
             static_cast<std::size_t>(clients) * messages, counters.frames_dropped,
             latencies.size() / seconds / clients);
  fmt::print("latency publish->client read: p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us\n",
             Percentile(latencies, 0.5), Percentile(latencies, 0.99), Percentile(latencies, 1.0));
  return latencies.empty() ? 1 : 0;
}

}  // namespace
}  // namespace handpick::foxglove_bridge

int main(int argc, char** argv) {
  CLI::App app{"Fan-out cost of handpick's Foxglove live view (bridge + web server, loopback)"};
  int clients = 4;
  int messages = 20000;
  double rate_hz = 0;
  app.add_option("--clients", clients, "Subscribed clients")->capture_default_str();
  app.add_option("--messages", messages, "Messages published")->capture_default_str();
  app.add_option("--rate", rate_hz, "Publish rate in Hz (0 = as fast as possible)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return handpick::foxglove_bridge::Run(clients, messages, rate_hz);
}
