#include "shared/app/env_file.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace handpick::app {
namespace {

// The message of the std::invalid_argument `text` is refused with.
std::string Refusal(const std::string& text) {
  try {
    ParseEnvFile(text, "/etc/default/handpick-operator");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

// The shipped /etc/default files read as systemd reads them.
TEST(EnvFile, ReadsAssignmentsSkipsCommentsAndBlankLinesAndUnquotes) {
  const auto settings = ParseEnvFile(
      "# comment\n"
      "\n"
      "; also a comment\n"
      "HANDPICK_DDS_PROFILE=/usr/share/handpick/dds/wifi-unicast.xml\n"
      "  HANDPICK_DDS_PEER = 192.168.1.20  \n"
      "HANDPICK_OPERATOR_ARGS=\"--source leapc --auto-start\"\n"
      "QUOTED='a \"b\" c'\n"
      "ESCAPED=\"say \\\"hi\\\"\"\n"
      "EMPTY=\n",
      "ops.env");
  ASSERT_EQ(settings.size(), 6u);
  EXPECT_EQ(settings[0].name, "HANDPICK_DDS_PROFILE");
  EXPECT_EQ(settings[0].value, "/usr/share/handpick/dds/wifi-unicast.xml");
  EXPECT_EQ(settings[0].origin, "ops.env:4");
  EXPECT_EQ(settings[1].name, "HANDPICK_DDS_PEER");
  EXPECT_EQ(settings[1].value, "192.168.1.20");
  EXPECT_EQ(settings[1].origin, "ops.env:5");
  EXPECT_EQ(settings[2].value, "--source leapc --auto-start");
  EXPECT_EQ(settings[3].value, "a \"b\" c");
  EXPECT_EQ(settings[4].value, "say \"hi\"");
  EXPECT_EQ(settings[5].name, "EMPTY");
  EXPECT_EQ(settings[5].value, "");
}

TEST(EnvFile, ABadLineIsRefusedWithFileLineWhatAndWhatToDo) {
  EXPECT_EQ(Refusal("# ok\nHANDPICK_DDS_DOMAIN 5\n"),
            "/etc/default/handpick-operator:2: 'HANDPICK_DDS_DOMAIN 5' is not an assignment; "
            "write NAME=value (e.g. HANDPICK_DDS_DOMAIN=5) or start the line with # to make it "
            "a comment");
  EXPECT_NE(Refusal("export HANDPICK_DDS_DOMAIN=5\n")
                .find(":1: 'export HANDPICK_DDS_DOMAIN' is "
                      "not a variable name"),
            std::string::npos);
  EXPECT_NE(Refusal("=5\n").find(":1: '' is not a variable name"), std::string::npos);
  EXPECT_NE(Refusal("1ABC=5\n").find("not starting with a digit"), std::string::npos);
  EXPECT_NE(Refusal("A=\"open\n").find(":1: the value's opening \" is never closed"),
            std::string::npos);
  EXPECT_NE(Refusal("A=\"x\" y\n").find("text after the closing quote"), std::string::npos);
  EXPECT_NE(Refusal("A=one \\\n two\n").find("put the whole value on one line"), std::string::npos);
}

TEST(EnvFile, AMissingFileSaysWhatToCheck) {
  try {
    ReadEnvFile("/nonexistent/handpick-operator");
    FAIL() << "a missing file was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "--env-file /nonexistent/handpick-operator: cannot read it (does it exist, and "
                 "may this user read it?)");
  }
}

TEST(EnvFile, EveryEnvFileArgumentInOrderUpToTheEndOfOptions) {
  EXPECT_EQ(
      EnvFileArguments({"--env-file", "a", "status", "--env-file=b", "--", "--env-file", "c"}),
      (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(EnvFileArguments({"--env-file"}).empty());  // CLI11 says the value is missing
}

}  // namespace
}  // namespace handpick::app
