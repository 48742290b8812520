#include "tests/operator_station/sources/leap_test_service.h"

#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "operator_station/sources/ndjson_line_reader.h"

namespace handpick::sources::testing {

std::vector<ServedFrame> LeapTestService::LoadFrames(const std::filesystem::path& recording) {
  NdjsonLineReader reader;
  if (!reader.Open(recording)) throw std::runtime_error("test recording: " + reader.error());
  std::vector<ServedFrame> frames;
  std::string_view line;
  while (reader.ReadLine(&line) == NdjsonLineReader::Status::kLine) {
    const auto json = nlohmann::json::parse(line, nullptr, false);
    if (!json.is_object() || !json.contains("timestamp")) continue;  // the header
    frames.push_back({std::string(line), json["timestamp"].get<std::int64_t>()});
  }
  return frames;
}

namespace {

// Below Linux's ephemeral range (32768–60999): a client retrying a port of that range while the
// service is down can be handed that very port for its own end and connect to itself, which
// then keeps the service from listening there again.
constexpr int kFirstServicePort = 20000;
constexpr int kServicePorts = 12000;

}  // namespace

LeapTestService::LeapTestService(std::uint16_t port) : port_(port) {
  if (port_ != 0) {
    Start();
    return;
  }
  static std::atomic<int> next{static_cast<int>(::getpid()) * 7919};
  for (int attempt = 0;; ++attempt) {
    port_ = static_cast<std::uint16_t>(kFirstServicePort + next++ % kServicePorts);
    try {
      Start();
      return;
    } catch (const std::runtime_error&) {
      if (attempt == 50) throw;  // the port was taken: try the next
    }
  }
}

LeapTestService::~LeapTestService() { Stop(); }

void LeapTestService::Start() {
  web::WebServerOptions options;
  options.port = port_;
  options.server_name = "leap-test-service";
  options.access.allow_missing_origin = true;  // the station is a program, not a page
  server_ = std::make_unique<web::WebServer>(options);
  web::WebSocketHandlers handlers;
  handlers.on_open = [this](const web::ClientPtr& client) { OnOpen(client); };
  handlers.on_text = [this](const web::ClientPtr&, std::string_view text) {
    std::lock_guard lock(mutex_);
    received_.emplace_back(text);
  };
  handlers.on_close = [this](const web::ClientPtr& client) {
    std::lock_guard lock(mutex_);
    if (client_ == client) client_.reset();
  };
  server_->HandleWebSocket("/v6.json", std::move(handlers));
  server_->Start();
  port_ = server_->port();
}

void LeapTestService::Stop() {
  if (!server_) return;
  server_->Stop();
  server_.reset();
  std::lock_guard lock(mutex_);
  client_.reset();
}

std::string LeapTestService::url() const {
  return "ws://127.0.0.1:" + std::to_string(port_) + "/v6.json";
}

// Like the Leap service: the version first, then the state of its device.
void LeapTestService::OnOpen(const web::ClientPtr& client) {
  client->SendText(nlohmann::json{{"serviceVersion", kServiceVersion}, {"version", 6}}.dump());
  client->SendText(
      R"({"event":{"state":{"attached":true,"id":"LP-TEST","streaming":true,"type":"peripheral"},"type":"deviceEvent"}})");
  std::lock_guard lock(mutex_);
  client_ = client;
  ++connections_;
}

web::ClientPtr LeapTestService::Client() const {
  std::lock_guard lock(mutex_);
  return client_;
}

bool LeapTestService::WaitForConnections(int count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (connections() < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool LeapTestService::Send(const std::string& text) {
  const web::ClientPtr client = Client();
  return client && client->SendText(text);
}

bool LeapTestService::SendDeviceEvent(bool attached, bool streaming) {
  return Send(nlohmann::json{{"event",
                              {{"type", "deviceEvent"},
                               {"state",
                                {{"attached", attached},
                                 {"streaming", streaming},
                                 {"id", "LP-TEST"},
                                 {"type", "peripheral"}}}}}}
                  .dump());
}

std::size_t LeapTestService::Stream(const std::vector<ServedFrame>& frames, double speed) {
  if (frames.empty()) return 0;
  const auto start = std::chrono::steady_clock::now();
  std::size_t sent = 0;
  for (const ServedFrame& frame : frames) {
    if (speed > 0) {
      const double offset_us =
          static_cast<double>(frame.timestamp_us - frames.front().timestamp_us) / speed;
      std::this_thread::sleep_until(
          start + std::chrono::microseconds(static_cast<std::int64_t>(offset_us)));
    }
    if (Send(frame.text)) ++sent;
  }
  return sent;
}

void LeapTestService::DropClient() {
  if (const web::ClientPtr client = Client()) client->Close("test: connection dropped");
}

std::vector<std::string> LeapTestService::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

int LeapTestService::connections() const {
  std::lock_guard lock(mutex_);
  return connections_;
}

}  // namespace handpick::sources::testing
