// The access rules of shared/web/access_policy.h without sockets: Host, Origin and token
// checks, the query parser, tokens, and the throttle that slows down repeated failures.
#include "shared/web/access_policy.h"

#include <gtest/gtest.h>

#include <set>

namespace handpick::web {
namespace {

using namespace std::chrono_literals;

RequestIdentity Page(std::string_view host, std::string_view origin, std::string_view query = {},
                     bool tls = false) {
  return {.host = host, .origin = origin, .query = query, .tls = tls};
}

TEST(CheckOrigin, AcceptsThePagesOwnOriginOnLoopbackAndLanAddresses) {
  const AccessPolicy policy;
  EXPECT_TRUE(CheckOrigin(policy, Page("127.0.0.1:8470", "http://127.0.0.1:8470")).allowed);
  EXPECT_TRUE(CheckOrigin(policy, Page("localhost:8470", "http://LOCALHOST:8470")).allowed);
  EXPECT_TRUE(CheckOrigin(policy, Page("[::1]:8470", "http://[::1]:8470")).allowed);
  EXPECT_TRUE(CheckOrigin(policy, Page("192.168.1.20:8470", "https://192.168.1.20:8470", {}, true))
                  .allowed);
}

TEST(CheckOrigin, RefusesOtherSitesMissingOriginsAndReboundNames) {
  const AccessPolicy policy;
  const AccessVerdict foreign = CheckOrigin(policy, Page("127.0.0.1:8470", "http://evil.example"));
  EXPECT_FALSE(foreign.allowed);
  EXPECT_EQ(foreign.status, 403);
  EXPECT_NE(foreign.reason.find("evil.example"), std::string::npos) << foreign.reason;
  EXPECT_FALSE(CheckOrigin(policy, Page("127.0.0.1:8470", "")).allowed);
  // DNS rebinding: the page's own origin, but a name this machine was never given.
  const AccessVerdict rebound =
      CheckOrigin(policy, Page("evil.example:8470", "http://evil.example:8470"));
  EXPECT_FALSE(rebound.allowed);
  EXPECT_NE(rebound.reason.find("host_names"), std::string::npos) << rebound.reason;
  // The scheme is part of the origin: a plain page may not talk to the TLS server.
  EXPECT_FALSE(
      CheckOrigin(policy, Page("10.0.0.2:8470", "http://10.0.0.2:8470", {}, true)).allowed);
  EXPECT_FALSE(CheckOrigin(policy, Page("", "http://127.0.0.1:8470")).allowed);
}

TEST(CheckOrigin, ConfiguredNamesExtraOriginsAndProgramsWithoutOrigin) {
  AccessPolicy policy{.allow_missing_origin = true,
                      .extra_origins = {"https://app.foxglove.dev"},
                      .host_names = {"orchard-laptop"}};
  EXPECT_TRUE(
      CheckOrigin(policy, Page("orchard-laptop:8470", "http://orchard-laptop:8470")).allowed);
  EXPECT_TRUE(CheckOrigin(policy, Page("127.0.0.1:8765", "https://app.foxglove.dev")).allowed);
  EXPECT_TRUE(CheckOrigin(policy, Page("127.0.0.1:8765", "")).allowed);
  EXPECT_FALSE(CheckOrigin(policy, Page("127.0.0.1:8765", "https://evil.example")).allowed);
}

TEST(CheckToken, NeedsTheSessionsTokenWhenItHasOne) {
  const AccessPolicy open;
  EXPECT_TRUE(CheckToken(open, Page("127.0.0.1", "", "")).allowed);
  const AccessPolicy guarded{.token = "abc123"};
  EXPECT_TRUE(CheckToken(guarded, Page("127.0.0.1", "", "token=abc123")).allowed);
  EXPECT_TRUE(CheckToken(guarded, Page("127.0.0.1", "", "x=1&token=abc123&y=2")).allowed);
  const AccessVerdict missing = CheckToken(guarded, Page("127.0.0.1", "", "x=1"));
  EXPECT_EQ(missing.status, 401);
  EXPECT_NE(missing.reason.find("no token"), std::string::npos);
  const AccessVerdict wrong = CheckToken(guarded, Page("127.0.0.1", "", "token=abc124"));
  EXPECT_EQ(wrong.status, 401);
  EXPECT_NE(wrong.reason.find("wrong token"), std::string::npos);
  EXPECT_FALSE(CheckToken(guarded, Page("127.0.0.1", "", "token=abc1234")).allowed);
  EXPECT_FALSE(CheckToken(guarded, Page("127.0.0.1", "", "token=")).allowed);
}

TEST(QueryValue, FindsAKeyAnywhereAndNothingElse) {
  EXPECT_EQ(QueryValue("a=1&token=xyz", "token"), "xyz");
  EXPECT_EQ(QueryValue("token=xyz", "token"), "xyz");
  EXPECT_EQ(QueryValue("mytoken=xyz", "token"), "");
  EXPECT_EQ(QueryValue("token", "token"), "");
  EXPECT_EQ(QueryValue("", "token"), "");
}

TEST(NewAccessToken, Is128RandomBitsInHex) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string token = NewAccessToken();
    ASSERT_EQ(token.size(), 32u);
    EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
    seen.insert(token);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(IsLoopbackAddress, OnlyAddressesNoOtherMachineReaches) {
  EXPECT_TRUE(IsLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(IsLoopbackAddress("127.1.2.3"));
  EXPECT_TRUE(IsLoopbackAddress("::1"));
  EXPECT_TRUE(IsLoopbackAddress("localhost"));
  EXPECT_FALSE(IsLoopbackAddress("0.0.0.0"));
  EXPECT_FALSE(IsLoopbackAddress("192.168.1.20"));
  EXPECT_FALSE(IsLoopbackAddress("::"));
}

TEST(FailureThrottle, DelaysAnAddressThatKeepsFailingAndLogsOnceAWindow) {
  FailureThrottle throttle;
  const auto start = FailureThrottle::Clock::time_point{} + 1h;
  std::vector<std::chrono::milliseconds> delays;
  int logged = 0;
  for (int i = 0; i < 10; ++i) {
    const auto decision = throttle.RecordFailure("10.0.0.9", start + i * 10ms);
    delays.push_back(decision.delay);
    logged += decision.log ? 1 : 0;
  }
  EXPECT_EQ(logged, 1);
  for (std::uint32_t i = 0; i < FailureThrottle::kFreeFailures; ++i) EXPECT_EQ(delays[i], 0ms);
  EXPECT_EQ(delays[3], 250ms);
  EXPECT_EQ(delays[4], 500ms);
  EXPECT_EQ(delays[9], 4000ms);  // capped
  // Another address is not slowed by this one.
  EXPECT_EQ(throttle.RecordFailure("10.0.0.10", start + 200ms).delay, 0ms);
  // A new window: logged again, with the count of the silent ones, and no delay at first.
  const auto later = throttle.RecordFailure("10.0.0.9", start + FailureThrottle::kWindow + 1s);
  EXPECT_TRUE(later.log);
  EXPECT_EQ(later.suppressed, 9u);
  EXPECT_EQ(later.delay, 0ms);
}

TEST(FailureThrottle, AFloodFromManyAddressesStaysBounded) {
  FailureThrottle throttle;
  const auto start = FailureThrottle::Clock::time_point{} + 1h;
  for (int i = 0; i < 5000; ++i) {
    throttle.RecordFailure("10.1." + std::to_string(i / 256) + "." + std::to_string(i % 256),
                           start + i * 1ms);
  }
  EXPECT_LE(throttle.tracked_addresses(), FailureThrottle::kMaxTrackedAddresses);
  // The newest address is still tracked: its fourth failure is delayed.
  for (int i = 0; i < 3; ++i) throttle.RecordFailure("10.1.19.135", start + 5001ms);
  EXPECT_GT(throttle.RecordFailure("10.1.19.135", start + 5002ms).delay, 0ms);
}

}  // namespace
}  // namespace handpick::web
