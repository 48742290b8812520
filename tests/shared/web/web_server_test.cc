// The web server over real loopback sockets: HTTP routes, WebSocket echo, subprotocol
// negotiation, ping/pong, close handshakes, many clients and a slow client next to a fast one;
// HTTPS/WSS with a self-signed certificate, plain text refused there, and refusals slowed down.
#include "shared/web/web_server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "shared/web/access_setup.h"
#include "tests/support/web_test_client.h"

namespace handpick::web {
namespace {

using namespace std::chrono_literals;
using testing::HttpCall;
using testing::WsTestClient;
namespace http = boost::beast::http;

constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

// Waits up to 10 s for `condition`; generous because CI machines are shared.
template <class Condition>
bool Eventually(Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

class WebServerTest : public ::testing::Test {
 protected:
  void StartServer(std::size_t max_queued_bytes = 8u << 20) {
    server_ = std::make_unique<WebServer>(
        WebServerOptions{.max_queued_bytes_per_client = max_queued_bytes});
    server_->HandleHttp("/state", [](const HttpRequest& request) {
      HttpResponse response;
      response.body =
          request.method + " " + request.path + " [" + request.query + "] " + request.body;
      response.headers.emplace_back("X-Handpick-Test", "yes");
      return response;
    });
    server_->HandleHttp("/broken", [](const HttpRequest&) -> HttpResponse {
      throw std::runtime_error("deliberate failure");
    });
    server_->HandleWebSocket("/echo", EchoHandlers());
    WebSocketHandlers foxglove = EchoHandlers();
    foxglove.subprotocol = kFoxgloveSubprotocol;
    server_->HandleWebSocket("/fox", foxglove);
    server_->Start();
  }

  WebSocketHandlers EchoHandlers() {
    WebSocketHandlers handlers;
    handlers.on_open = [this](const ClientPtr& client) {
      const std::lock_guard lock(mutex_);
      opened_.push_back(client);
    };
    handlers.on_text = [](const ClientPtr& client, std::string_view text) {
      client->SendText(std::string(text));
    };
    handlers.on_binary = [](const ClientPtr& client, std::string_view bytes) {
      client->SendBinary(std::string(bytes));
    };
    handlers.on_close = [this](const ClientPtr&) { ++closed_; };
    return handlers;
  }

  std::vector<ClientPtr> Opened() {
    const std::lock_guard lock(mutex_);
    return opened_;
  }
  bool WaitForOpened(std::size_t count) {
    return Eventually([&] { return Opened().size() >= count; });
  }

  std::unique_ptr<WebServer> server_;
  std::mutex mutex_;
  std::vector<ClientPtr> opened_;
  std::atomic<int> closed_{0};
};

// The console, the dashboard and the Foxglove server say where to open them the same way.
TEST(OpenUrls, PagesCarryTheTokenInTheFragmentWebSocketsInTheQuery) {
  PreparedAccess access;
  access.policy.token = "abc";
  EXPECT_EQ(OpenUrls(access, "127.0.0.1", 8470),
            std::vector<std::string>{"http://127.0.0.1:8470/#token=abc"});
  EXPECT_EQ(OpenUrls(access, "::1", 8765, UrlKind::kWebSocket),
            std::vector<std::string>{"ws://[::1]:8765/?token=abc"});
  access.tls = TlsFiles{};
  access.policy.token.clear();
  EXPECT_EQ(OpenUrls(access, "127.0.0.1", 8470),
            std::vector<std::string>{"https://127.0.0.1:8470/"});
  EXPECT_EQ(OpenUrls(access, "127.0.0.1", 8765, UrlKind::kWebSocket),
            std::vector<std::string>{"wss://127.0.0.1:8765/"});
}

TEST(AnnounceUrls, OneLinePerUrlThenTheCertificate) {
  PreparedAccess access;
  std::ostringstream plain;
  AnnounceUrls(plain, "foxglove", {"ws://127.0.0.1:8765/"}, access);
  EXPECT_EQ(plain.str(), "foxglove: ws://127.0.0.1:8765/\n");
  access.fingerprint = "AB:CD";
  std::ostringstream tls;
  AnnounceUrls(tls, "dashboard",
               {"https://10.0.0.2:8471/#token=t", "https://10.0.0.3:8471/#token=t"}, access);
  EXPECT_EQ(tls.str(),
            "dashboard: https://10.0.0.2:8471/#token=t\ndashboard: https://10.0.0.3:8471/#token=t\n"
            "dashboard: TLS certificate AB:CD (accept it in the browser only if it shows the "
            "same)\n");
}

TEST_F(WebServerTest, HttpRouteSeesMethodPathQueryAndBody) {
  StartServer();
  const auto get = HttpCall(server_->port(), http::verb::get, "/state?a=1&b=2");
  EXPECT_EQ(get.status, 200);
  EXPECT_EQ(get.body, "GET /state [a=1&b=2] ");
  EXPECT_EQ(get.header("X-Handpick-Test"), "yes");
  EXPECT_EQ(get.content_type, "text/plain; charset=utf-8");
  const auto post = HttpCall(server_->port(), http::verb::post, "/state", "payload");
  EXPECT_EQ(post.body, "POST /state [] payload");
}

TEST_F(WebServerTest, UnknownPathIs404AndThrowingHandlerIs500) {
  StartServer();
  const auto missing = HttpCall(server_->port(), http::verb::get, "/nope");
  EXPECT_EQ(missing.status, 404);
  EXPECT_NE(missing.body.find("/nope"), std::string::npos);
  const auto broken = HttpCall(server_->port(), http::verb::get, "/broken");
  EXPECT_EQ(broken.status, 500);
  EXPECT_NE(broken.body.find("deliberate failure"), std::string::npos);
}

TEST_F(WebServerTest, EchoesTextAndBinaryAndCountsClients) {
  StartServer();
  WsTestClient client(server_->port(), "/echo");
  ASSERT_TRUE(WaitForOpened(1));
  EXPECT_EQ(server_->client_count(), 1u);
  client.SendText("hello");
  EXPECT_EQ(client.Read(), "hello");
  EXPECT_FALSE(client.last_was_binary());
  client.SendBinary(std::string("\x01\x00\xff", 3));
  EXPECT_EQ(client.Read(), std::string("\x01\x00\xff", 3));
  EXPECT_TRUE(client.last_was_binary());
  EXPECT_NE(Opened().front()->remote_address().find("127.0.0.1:"), std::string::npos);
  client.Close();
  EXPECT_TRUE(Eventually([&] { return closed_ == 1 && server_->client_count() == 0; }));
  EXPECT_FALSE(Opened().front()->SendText("gone")) << "a closed client accepted a message";
  EXPECT_EQ(Opened().front()->queued_bytes(), 0u);
}

TEST_F(WebServerTest, NegotiatesTheRequiredSubprotocol) {
  StartServer();
  WsTestClient offered(server_->port(), "/fox", kFoxgloveSubprotocol);
  EXPECT_EQ(offered.selected_subprotocol(), kFoxgloveSubprotocol);
  WsTestClient in_list(server_->port(), "/fox", std::string("x.v2, ") + kFoxgloveSubprotocol);
  EXPECT_EQ(in_list.selected_subprotocol(), kFoxgloveSubprotocol);
  EXPECT_THROW(WsTestClient(server_->port(), "/fox"), boost::system::system_error);
  EXPECT_THROW(WsTestClient(server_->port(), "/fox", "other.v1"), boost::system::system_error);
  EXPECT_THROW(WsTestClient(server_->port(), "/no-such-socket"), boost::system::system_error);
}

TEST_F(WebServerTest, AnswersPingsWithPongs) {
  StartServer();
  WsTestClient client(server_->port(), "/echo");
  EXPECT_TRUE(client.PingPong("p1"));
}

TEST_F(WebServerTest, CloseFlushesQueuedMessagesThenSendsTheReason) {
  StartServer();
  WsTestClient client(server_->port(), "/echo");
  ASSERT_TRUE(WaitForOpened(1));
  const ClientPtr server_side = Opened().front();
  EXPECT_TRUE(server_side->SendText("last words"));
  server_side->Close("bye");
  EXPECT_FALSE(server_side->SendText("too late"));
  EXPECT_EQ(client.Read(), "last words");
  EXPECT_EQ(client.Read(), std::nullopt);
  EXPECT_EQ(client.close_reason().code, boost::beast::websocket::close_code::normal);
  EXPECT_EQ(std::string(client.close_reason().reason.c_str()), "bye");
  EXPECT_TRUE(Eventually([&] { return closed_ == 1; }));
}

TEST_F(WebServerTest, StopClosesConnectedClients) {
  StartServer();
  WsTestClient client(server_->port(), "/echo");
  ASSERT_TRUE(WaitForOpened(1));
  server_->Stop();
  EXPECT_EQ(client.Read(), std::nullopt);
  EXPECT_EQ(std::string(client.close_reason().reason.c_str()), "server stopping");
  EXPECT_EQ(closed_, 1);
  server_->Stop();  // idempotent
}

TEST_F(WebServerTest, BroadcastReachesManyClientsInOrder) {
  StartServer();
  constexpr int kClients = 16;
  constexpr int kMessages = 50;
  std::vector<std::unique_ptr<WsTestClient>> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.push_back(std::make_unique<WsTestClient>(server_->port(), "/echo"));
  }
  ASSERT_TRUE(WaitForOpened(kClients));
  for (int m = 0; m < kMessages; ++m) {
    for (const ClientPtr& client : Opened()) EXPECT_TRUE(client->SendText(std::to_string(m)));
  }
  for (auto& client : clients) {
    for (int m = 0; m < kMessages; ++m) ASSERT_EQ(client->Read(), std::to_string(m));
  }
}

TEST_F(WebServerTest, SlowClientLosesMessagesWithoutStallingAFastOne) {
  constexpr std::size_t kLimit = 256u << 10;
  StartServer(kLimit);
  WsTestClient slow(server_->port(), "/echo");  // never reads
  slow.socket().set_option(boost::asio::socket_base::receive_buffer_size(4096));
  ASSERT_TRUE(WaitForOpened(1));
  WsTestClient fast(server_->port(), "/echo");
  ASSERT_TRUE(WaitForOpened(2));
  const ClientPtr slow_side = Opened()[0];
  const ClientPtr fast_side = Opened()[1];

  constexpr int kMessages = 1000;  // 16 MiB in total, far more than socket buffers hold
  const std::string filler(16u << 10, 'x');
  std::atomic<int> fast_received{0};
  std::thread reader([&] {
    for (int m = 0; m < kMessages; ++m) {
      const auto message = fast.Read();
      if (!message || message->substr(0, message->find(' ')) != std::to_string(m)) return;
      ++fast_received;
    }
  });
  int slow_dropped = 0;
  std::size_t slow_peak_queue = 0;
  for (int m = 0; m < kMessages; ++m) {
    std::string message = std::to_string(m) + " " + filler;
    // Pace to the fast client (it may lag a little, never drop).
    ASSERT_TRUE(Eventually([&] { return fast_side->queued_bytes() < kLimit / 2; }));
    EXPECT_TRUE(fast_side->SendBinary(message));
    if (!slow_side->SendBinary(std::move(message))) ++slow_dropped;
    slow_peak_queue = std::max(slow_peak_queue, slow_side->queued_bytes());
  }
  reader.join();
  EXPECT_EQ(fast_received, kMessages);
  EXPECT_GT(slow_dropped, kMessages / 2);
  EXPECT_LE(slow_peak_queue, kLimit);
  EXPECT_EQ(server_->client_count(), 2u);
}

TEST(WebServerStartTest, BusyPortGivesAClearError) {
  WebServer first(WebServerOptions{});
  first.Start();
  WebServer second(WebServerOptions{.port = first.port()});
  try {
    second.Start();
    FAIL() << "second server on the same port started";
  } catch (const std::runtime_error& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("cannot listen on 127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("in use"), std::string::npos) << text;
  }
}

TEST(WebServerStartTest, BadBindAddressGivesAClearError) {
  WebServer server(WebServerOptions{.bind_address = "not-an-address"});
  EXPECT_THROW(server.Start(), std::runtime_error);
}

// A TLS-only server with a certificate made for the test, and the token guarding /ws and /state.
class TlsWebServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("handpick-tls-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder_);
    files_ = EnsureSelfSignedCertificate(folder_, {"localhost", "127.0.0.1"});
    server_ = std::make_unique<WebServer>(
        WebServerOptions{.access = AccessPolicy{.token = "secret"}, .tls = files_});
    server_->HandleHttp("/", [](const HttpRequest&) { return HttpResponse{.body = "page"}; });
    server_->HandleHttp(
        "/state", [](const HttpRequest&) { return HttpResponse{.body = "state"}; },
        RouteAccess::kTokenRequired);
    WebSocketHandlers echo;
    echo.on_text = [](const ClientPtr& client, std::string_view text) {
      client->SendText(std::string(text));
    };
    server_->HandleWebSocket("/ws", echo);
    server_->Start();
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove_all(folder_);
  }

  std::filesystem::path folder_;
  TlsFiles files_;
  std::unique_ptr<WebServer> server_;
};

TEST_F(TlsWebServerTest, ServesHttpsAndAnswersPlainTextWithWhatToDo) {
  const auto page = testing::HttpsCall(server_->port(), http::verb::get, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.body, "page");
  EXPECT_EQ(testing::HttpsCall(server_->port(), http::verb::get, "/state").status, 401);
  EXPECT_EQ(testing::HttpsCall(server_->port(), http::verb::get, "/state?token=secret").status,
            200);
  const auto plain = HttpCall(server_->port(), http::verb::get, "/");
  EXPECT_EQ(plain.status, 400);
  EXPECT_NE(plain.body.find("HTTPS only"), std::string::npos) << plain.body;
  // The key is the owner's only; the fingerprint names the certificate.
  const auto key_mode = std::filesystem::status(files_.private_key_file).permissions();
  EXPECT_EQ(key_mode & std::filesystem::perms::group_read, std::filesystem::perms::none);
  EXPECT_EQ(key_mode & std::filesystem::perms::others_read, std::filesystem::perms::none);
  const std::string fingerprint = CertificateFingerprint(files_.certificate_file);
  EXPECT_EQ(fingerprint.size(), std::string("SHA-256 ").size() + 32 * 3 - 1) << fingerprint;
  // Made once: a second call keeps the same certificate.
  EnsureSelfSignedCertificate(folder_, {"localhost"});
  EXPECT_EQ(CertificateFingerprint(files_.certificate_file), fingerprint);
}

TEST_F(TlsWebServerTest, WssNeedsTheHttpsOriginAndTheToken) {
  const testing::WsHandshake own{.tls = true};
  EXPECT_EQ(testing::TryUpgrade(server_->port(), "/ws?token=secret", own).status, 101);
  EXPECT_EQ(testing::TryUpgrade(server_->port(), "/ws", own).status, 401);
  const testing::WsHandshake plain_origin{.origin = "http://127.0.0.1", .tls = true};
  EXPECT_EQ(testing::TryUpgrade(server_->port(), "/ws?token=secret", plain_origin).status, 403);
}

TEST(WebServerLoadTest, BadCertificateIsAClearError) {
  WebServer server(WebServerOptions{
      .tls = TlsFiles{.certificate_file = "/nonexistent/cert.pem", .private_key_file = "/x"}});
  try {
    server.Start();
    FAIL() << "started without a certificate";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/cert.pem"), std::string::npos)
        << error.what();
  }
}

// Refusals from one address come later and later; a correct request right after is answered at
// once, so someone else's flood never slows the operator's page. The lower bound is the
// throttle's own timer, the upper bound only a generous safety margin.
TEST(WebServerThrottleTest, RepeatedRefusalsAreSlowedAndACorrectRequestIsNot) {
  WebServer server(WebServerOptions{.access = AccessPolicy{.token = "secret"}});
  WebSocketHandlers handlers;
  server.HandleWebSocket("/ws", handlers);
  server.Start();
  const testing::WsHandshake own;
  std::chrono::steady_clock::duration slowest{};
  for (std::uint32_t i = 0; i < FailureThrottle::kFreeFailures + 3; ++i) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(testing::TryUpgrade(server.port(), "/ws?token=guess", own).status, 401);
    slowest = std::max(slowest, std::chrono::steady_clock::now() - start);
  }
  EXPECT_GE(slowest, 1000ms) << "the 6th refusal was not delayed by the throttle";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(testing::TryUpgrade(server.port(), "/ws?token=secret", own).status, 101);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

}  // namespace
}  // namespace handpick::web
