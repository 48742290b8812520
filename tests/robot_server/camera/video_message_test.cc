// A console page's video messages: join, answer, ice and leave parsed, everything else refused
// with what is wrong; the camera's signals as the page's JSON.
#include "operator_station/console/video_message.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "shared/wire/camera_signal.h"

namespace handpick::console {
namespace {

VideoMessage Parsed(const std::string& text) {
  const auto parsed = ParseVideoMessage(text);
  EXPECT_TRUE(parsed) << text;
  if (!parsed) return {};
  if (const auto* error = std::get_if<std::string>(&*parsed)) ADD_FAILURE() << *error;
  return std::holds_alternative<VideoMessage>(*parsed) ? std::get<VideoMessage>(*parsed)
                                                       : VideoMessage{};
}

std::string Refusal(const std::string& text) {
  const auto parsed = ParseVideoMessage(text);
  if (!parsed || !std::holds_alternative<std::string>(*parsed)) {
    ADD_FAILURE() << "accepted: " << text;
    return "";
  }
  return std::get<std::string>(*parsed);
}

TEST(VideoMessage, CommandsAndOtherTypesAreNotVideoMessages) {
  EXPECT_FALSE(ParseVideoMessage(R"({"type":"command","command":"e-stop"})"));
  EXPECT_FALSE(ParseVideoMessage("not json"));
  EXPECT_FALSE(ParseVideoMessage("[1,2]"));
}

TEST(VideoMessage, JoinAnswerIceAndLeaveAreParsed) {
  EXPECT_EQ(Parsed(R"({"type":"video","kind":"join"})").kind, handpick_SIGNAL_JOIN);
  EXPECT_EQ(Parsed(R"({"type":"video","kind":"leave"})").kind, handpick_SIGNAL_LEAVE);
  const VideoMessage answer = Parsed(R"({"type":"video","kind":"answer","sdp":"v=0\r\n"})");
  EXPECT_EQ(answer.kind, handpick_SIGNAL_ANSWER);
  EXPECT_EQ(answer.text, "v=0\r\n");
  const VideoMessage ice = Parsed(
      R"({"type":"video","kind":"ice","candidate":"candidate:1 1 udp 1 ::1 9 typ host","mline":2})");
  EXPECT_EQ(ice.kind, handpick_SIGNAL_ICE);
  EXPECT_EQ(ice.mline_index, 2);
  EXPECT_EQ(ice.text, "candidate:1 1 udp 1 ::1 9 typ host");
}

TEST(VideoMessage, MalformedOnesSayWhatIsWrong) {
  EXPECT_NE(Refusal(R"({"type":"video","kind":"offer","sdp":"v=0"})").find("join, answer"),
            std::string::npos);
  EXPECT_NE(Refusal(R"({"type":"video","kind":"answer"})").find("\"sdp\" must be a string"),
            std::string::npos);
  EXPECT_NE(Refusal(R"({"type":"video","kind":"ice","candidate":"c","mline":-1})").find("mline"),
            std::string::npos);
  EXPECT_NE(Refusal(R"({"type":"video","kind":"ice","candidate":"c","mline":1.5})").find("mline"),
            std::string::npos);
}

TEST(VideoMessage, TextsBeyondTheWireBoundAreRefused) {
  const std::string long_sdp(wire::kMaxSignalText + 1, 'a');
  EXPECT_NE(Refusal(R"({"type":"video","kind":"answer","sdp":")" + long_sdp + "\"}").find("8191"),
            std::string::npos);
  const std::string fits(wire::kMaxSignalText, 'a');
  EXPECT_EQ(Parsed(R"({"type":"video","kind":"answer","sdp":")" + fits + "\"}").text.size(),
            wire::kMaxSignalText);
  const std::string long_candidate(kMaxCandidateLength + 1, 'c');
  EXPECT_NE(Refusal(R"({"type":"video","kind":"ice","candidate":")" + long_candidate + "\"}")
                .find("candidate"),
            std::string::npos);
}

TEST(VideoMessage, CameraSignalsBecomeThePagesJson) {
  using nlohmann::json;
  EXPECT_EQ(json::parse(VideoJsonForPage(handpick_SIGNAL_OFFER, "v=0", 0)),
            (json{{"type", "video"}, {"kind", "offer"}, {"sdp", "v=0"}}));
  EXPECT_EQ(json::parse(VideoJsonForPage(handpick_SIGNAL_ICE, "candidate:x", 1)),
            (json{{"type", "video"}, {"kind", "ice"}, {"candidate", "candidate:x"}, {"mline", 1}}));
  EXPECT_EQ(json::parse(VideoJsonForPage(handpick_SIGNAL_LEAVE, "too many", 0))["reason"],
            "too many");
}

TEST(CameraSignal, TooLongTextOrRobotIdMakesNoSample) {
  EXPECT_TRUE(wire::MakeCameraSignal("arm1", {.viewer_id = 7, .text = "v=0"}));
  const std::string too_long(wire::kMaxSignalText + 1, 'x');
  EXPECT_FALSE(wire::MakeCameraSignal("arm1", {.viewer_id = 7, .text = too_long}));
  EXPECT_FALSE(wire::MakeCameraSignal(std::string(40, 'r'), {.viewer_id = 7}));
}

}  // namespace
}  // namespace handpick::console
