// Parsing the page's command messages, the station's console inbox, and the page itself.
#include "operator_station/console/console_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "operator_station/console/console_page.h"
#include "operator_station/station/console_command_inbox.h"

namespace handpick::console {
namespace {

std::string ErrorOf(std::string_view text) {
  const auto parsed = ParseConsoleCommand(text);
  const auto* error = std::get_if<std::string>(&parsed);
  return error ? *error : std::string();
}

TEST(ConsoleCommandTest, ParsesNameValueAndId) {
  const auto parsed =
      ParseConsoleCommand(R"({"type":"command","id":9,"command":"speed","value":0.5})");
  ASSERT_TRUE(std::holds_alternative<ConsoleCommand>(parsed)) << ErrorOf("");
  const auto& command = std::get<ConsoleCommand>(parsed);
  EXPECT_EQ(command.id, 9u);
  EXPECT_EQ(command.name, "speed");
  EXPECT_DOUBLE_EQ(command.value, 0.5);
}

TEST(ConsoleCommandTest, RefusesWhatIsNotACommand) {
  EXPECT_EQ(ErrorOf("e-stop"), "message is not a JSON object");
  EXPECT_EQ(ErrorOf("[1,2]"), "message is not a JSON object");
  EXPECT_EQ(ErrorOf(R"({"type":"hello"})"), "message type is not \"command\"");
  EXPECT_NE(ErrorOf(R"({"type":"command"})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"E-STOP"})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"a/b"})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":")" + std::string(33, 'a') + R"("})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"ready","id":-1})"), "");
}

TEST(ConsoleCommandTest, RefusesValuesOutsideZeroToOne) {
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"speed","value":1.5})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"speed","value":-0.1})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"speed","value":"fast"})"), "");
  EXPECT_NE(ErrorOf(R"({"type":"command","command":"speed","value":1e999})"), "");
  EXPECT_EQ(ErrorOf(R"({"type":"command","command":"speed","value":1})"), "");
}

TEST(ConsoleCommandTest, ReplyIsOneJsonLine) {
  EXPECT_EQ(ReplyJson(3, {true, "ready queued"}),
            R"({"accepted":true,"id":3,"text":"ready queued","type":"reply"})");
}

TEST(ConsoleCommandInboxTest, DrainsInOrderAndRefusesWhenFull) {
  station::ConsoleCommandInbox inbox;
  for (std::size_t i = 0; i < station::ConsoleCommandInbox::kCapacity; ++i) {
    ASSERT_TRUE(inbox.Push({handpick_CMD_SET_SPEED, static_cast<double>(i) / 100}));
  }
  EXPECT_FALSE(inbox.Push({handpick_CMD_SET_SPEED, 1.0}));
  std::vector<double> values;
  EXPECT_EQ(inbox.Drain([&](const station::QueuedCommand& c) { values.push_back(c.value); }),
            station::ConsoleCommandInbox::kCapacity);
  ASSERT_EQ(values.size(), station::ConsoleCommandInbox::kCapacity);
  EXPECT_DOUBLE_EQ(values[1], 0.01);
  EXPECT_TRUE(inbox.Push({handpick_CMD_SET_SPEED, 1.0}));  // room again after the drain
  EXPECT_EQ(inbox.Drain([](const station::QueuedCommand&) {}), 1u);
}

// An emergency stop gets in when the queue is full and goes out before everything queued.
TEST(ConsoleCommandInboxTest, AnEmergencyStopIsNeverRefusedAndGoesFirst) {
  station::ConsoleCommandInbox inbox;
  for (std::size_t i = 0; i < station::ConsoleCommandInbox::kCapacity; ++i) {
    ASSERT_TRUE(inbox.Push({handpick_CMD_SET_SPEED, 0.5}));
  }
  EXPECT_TRUE(inbox.Push({handpick_CMD_EMERGENCY_STOP, 0}));
  EXPECT_TRUE(inbox.Push({handpick_CMD_EMERGENCY_STOP, 0}));  // twice is one stop
  std::vector<handpick_CommandKind> kinds;
  EXPECT_EQ(inbox.Drain([&](const station::QueuedCommand& c) { kinds.push_back(c.kind); }),
            station::ConsoleCommandInbox::kCapacity + 1);
  ASSERT_FALSE(kinds.empty());
  EXPECT_EQ(kinds.front(), handpick_CMD_EMERGENCY_STOP);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), handpick_CMD_EMERGENCY_STOP), 1);
}

TEST(ConsolePageTest, FetchesNothingFromAnywhereElse) {
  const std::string page = ConsolePage(false);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("@import"), std::string::npos);
  // Every src= and href= is either absent or a data: URL.
  const std::regex reference(R"((src|href)\s*=\s*"([^"]*)\")");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), reference);
       it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[2].str().rfind("data:", 0), 0u) << (*it)[0].str();
  }
}

TEST(ConsolePageTest, OperatorPageHasEveryControl) {
  const std::string page = ConsolePage(false);
  for (const char* command : {"zero", "ready", "drop", "tracking-on", "tracking-off", "self-check",
                              "yes", "no", "reset", "e-stop"}) {
    EXPECT_NE(page.find(std::string("data-command=\"") + command + "\""), std::string::npos)
        << command;
  }
  EXPECT_NE(page.find("id=\"speed-send\""), std::string::npos);
  EXPECT_NE(page.find("id=\"gesture-send\""), std::string::npos);
}

TEST(ConsolePageTest, DashboardPageHasNoControls) {
  const std::string page = ConsolePage(true);
  EXPECT_EQ(page.find("data-command=\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"estop\""), std::string::npos);
  EXPECT_EQ(page.find("<button"), std::string::npos);
  EXPECT_NE(page.find("<body data-console-mode=\"dashboard\">"), std::string::npos);
  EXPECT_NE(page.find("id=\"arm-side\""), std::string::npos);  // the views stay
  EXPECT_NE(page.find("id=\"camera-video\""), std::string::npos);
}

}  // namespace
}  // namespace handpick::console
