// The Leap service's messages (protocol 6) read without a socket: the version announcement,
// device events in both shapes, frames through the Leap JSON decoder, and every refusal with
// its reason; and the service URL's parsing.
#include "operator_station/sources/leap_service_reader.h"

#include <gtest/gtest.h>

#include "operator_station/sources/leap_service_url.h"

namespace handpick::sources {
namespace {

using Kind = LeapServiceReader::Kind;

constexpr char kFrame[] =
    R"({"id":42,"timestamp":1000000,"hands":[{"id":7,"type":"right","palmPosition":[1,200,3],)"
    R"("palmVelocity":[0,0,0],"palmNormal":[0,-1,0],"direction":[0,0,-1]}],"pointables":[]})";

class LeapServiceReaderTest : public ::testing::Test {
 protected:
  Kind Read(std::string_view message) { return reader_.Read(message, &frame_, &gestures_); }

  LeapServiceReader reader_{HandPreference::kPreferRight};
  hand::HandFrame frame_;
  LeapServiceGestures gestures_;
};

TEST_F(LeapServiceReaderTest, ReadsTheVersionAnnouncementWithTheServiceVersion) {
  EXPECT_EQ(Read(R"({"serviceVersion":"2.3.1+33747","version":6})"), Kind::kVersion);
  EXPECT_EQ(reader_.service_version(), "2.3.1+33747");
  EXPECT_EQ(Read(R"({"version":6})"), Kind::kVersion);
  EXPECT_EQ(reader_.service_version(), "");
}

TEST_F(LeapServiceReaderTest, RefusesAnotherProtocolVersionSayingWhich) {
  EXPECT_EQ(Read(R"({"serviceVersion":"9","version":7})"), Kind::kUnsupported);
  EXPECT_NE(reader_.error().find("version 7"), std::string::npos) << reader_.error();
}

TEST_F(LeapServiceReaderTest, ReadsDeviceEventsOfProtocolSix) {
  ASSERT_EQ(Read(R"({"event":{"type":"deviceEvent","state":{"attached":true,"streaming":true,)"
                 R"("id":"LP1","type":"peripheral"}}})"),
            Kind::kDevice);
  EXPECT_TRUE(reader_.device().attached);
  EXPECT_TRUE(reader_.device().streaming);
  ASSERT_EQ(Read(R"({"event":{"type":"deviceEvent","state":{"attached":true,"streaming":false}}})"),
            Kind::kDevice);
  EXPECT_TRUE(reader_.device().attached);
  EXPECT_FALSE(reader_.device().streaming);
  ASSERT_EQ(Read(R"({"event":{"type":"deviceEvent","state":{"attached":false,"streaming":true}}})"),
            Kind::kDevice);
  EXPECT_FALSE(reader_.device().attached);
  EXPECT_FALSE(reader_.device().streaming) << "a detached device cannot stream";
}

TEST_F(LeapServiceReaderTest, ReadsTheOlderDeviceConnectEventWithABooleanState) {
  ASSERT_EQ(Read(R"({"event":{"type":"deviceConnect","state":false}})"), Kind::kDevice);
  EXPECT_FALSE(reader_.device().attached);
  ASSERT_EQ(Read(R"({"event":{"type":"deviceConnect","state":true}})"), Kind::kDevice);
  EXPECT_TRUE(reader_.device().streaming);
}

TEST_F(LeapServiceReaderTest, IgnoresOtherEventTypes) {
  EXPECT_EQ(Read(R"({"event":{"type":"trackingModeChanged","state":{}}})"), Kind::kIgnored);
}

TEST_F(LeapServiceReaderTest, DecodesFramesThroughTheLeapJsonDecoder) {
  ASSERT_EQ(Read(kFrame), Kind::kFrame);
  EXPECT_EQ(frame_.frame_id, 42);
  EXPECT_EQ(frame_.timestamp_us, 1000000);
  ASSERT_TRUE(frame_.hand.has_value());
  EXPECT_DOUBLE_EQ(frame_.hand->palm_position_mm.y(), 200);
}

TEST_F(LeapServiceReaderTest, RefusesMalformedAndTruncatedMessagesSayingWhy) {
  const std::string frame = kFrame;
  for (const std::string& bad :
       {std::string("not json"), frame.substr(0, frame.size() / 2), std::string("[1,2]"),
        std::string(R"({"event":{"state":{}}})"),
        std::string(R"({"event":{"type":"deviceEvent"}})"),
        std::string(R"({"event":{"type":"deviceEvent","state":"on"}})"),
        std::string(R"({"id":1,"timestamp":5,"hands":[{"id":1,"type":"right",)"
                    R"("palmPosition":[1,2]}],"pointables":[]})")}) {
    EXPECT_EQ(Read(bad), Kind::kMalformed) << bad;
    EXPECT_FALSE(reader_.error().empty()) << bad;
  }
  EXPECT_NE(reader_.error().find("palmPosition"), std::string::npos) << reader_.error();
}

TEST_F(LeapServiceReaderTest, ResetForgetsTheServiceAndItsDevice) {
  Read(R"({"serviceVersion":"2.3.1","version":6})");
  Read(R"({"event":{"type":"deviceConnect","state":true}})");
  reader_.Reset();
  EXPECT_EQ(reader_.service_version(), "");
  EXPECT_FALSE(reader_.device().attached);
}

TEST(LeapServiceUrlTest, ParsesTheDefaultAndFillsMissingPortAndPath) {
  std::string error;
  const auto full = ParseLeapServiceUrl(kDefaultLeapServiceUrl, &error);
  ASSERT_TRUE(full) << error;
  EXPECT_EQ(full->host, "127.0.0.1");
  EXPECT_EQ(full->port, 6437);
  EXPECT_EQ(full->path, "/v6.json");
  EXPECT_EQ(full->ToString(), kDefaultLeapServiceUrl);
  const auto bare = ParseLeapServiceUrl("ws://leap-host", &error);
  ASSERT_TRUE(bare) << error;
  EXPECT_EQ(bare->ToString(), "ws://leap-host:6437/v6.json");
  const auto other = ParseLeapServiceUrl("ws://10.0.0.5:7000/", &error);
  ASSERT_TRUE(other) << error;
  EXPECT_EQ(other->ToString(), "ws://10.0.0.5:7000/v6.json");
  const auto ipv6 = ParseLeapServiceUrl("ws://[::1]:6437/v6.json", &error);
  ASSERT_TRUE(ipv6) << error;
  EXPECT_EQ(ipv6->host, "::1");
  EXPECT_EQ(ipv6->ToString(), "ws://[::1]:6437/v6.json");
}

TEST(LeapServiceUrlTest, RefusesBadUrlsSayingWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"wss://127.0.0.1:6437", "ws://"},       {"ws://:6437/v6.json", "no host"},
      {"ws://127.0.0.1:0/v6.json", "port"},    {"ws://127.0.0.1:70000", "1 to 65535"},
      {"ws://127.0.0.1:64x/", "port \"64x\""}, {"ws://[::1/v6.json", "']'"}};
  for (const auto& [url, expected] : cases) {
    std::string error;
    EXPECT_FALSE(ParseLeapServiceUrl(url, &error)) << url;
    EXPECT_NE(error.find(expected), std::string::npos) << url << ": " << error;
  }
  EXPECT_TRUE(IsLeapServiceUrl("wss://x")) << "refused by the parser, not taken for a file";
  EXPECT_FALSE(IsLeapServiceUrl("/data/wave.ndjson.gz"));
}

}  // namespace
}  // namespace handpick::sources
