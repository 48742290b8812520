// Fuzz target: text as a user configuration (robot or operator, chosen by the first byte)
// parsed, merged over the built-in defaults and validated the way LoadOver does; a robot
// configuration that validates is then given to the robot controller, whose start-up checks
// may refuse it only with a ConfigError. Every accepted configuration must print and re-parse
// to the same message.
#include <google/protobuf/util/message_differencer.h>

#include <memory>
#include <string>

#include "robot_server/core/robot_controller.h"
#include "shared/config/config_loader.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

extern const char kRobotDefaultsText[];
extern const char kOperatorDefaultsText[];

namespace {

namespace config = handpick::config;
using google::protobuf::Message;

// Defaults, then `user_text` merged over them, then validation; true when it is accepted.
bool LoadText(const char* defaults_text, std::string_view user_text, Message* out) {
  const std::string file = "fuzz.pbtxt";
  HANDPICK_FUZZ_CHECK(config::ParseText(defaults_text, "<built-in defaults>", out, nullptr).empty(),
                      "built-in defaults parse");
  std::unique_ptr<Message> user(out->New());
  google::protobuf::TextFormat::ParseInfoTree locations;
  const auto parse_issues = config::ParseText(user_text, file, user.get(), &locations);
  for (const auto& issue : parse_issues)
    HANDPICK_FUZZ_CHECK(!issue.reason.empty(), "issue says why");
  if (!parse_issues.empty()) return false;
  out->MergeFrom(*user);
  const auto issues = config::Validate(*out, file, &locations);
  for (const auto& issue : issues) HANDPICK_FUZZ_CHECK(!issue.field.empty(), "issue names a field");
  return issues.empty();
}

void CheckPrintsBack(const Message& accepted) {
  std::unique_ptr<Message> reparsed(accepted.New());
  HANDPICK_FUZZ_CHECK(
      config::ParseText(config::ToText(accepted), "printed", reparsed.get(), nullptr).empty(),
      "a printed configuration parses");
  HANDPICK_FUZZ_CHECK(google::protobuf::util::MessageDifferencer::Equals(accepted, *reparsed),
                      "a printed configuration re-parses to the same values");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handpick::fuzz::FuzzInput input({data, size});
  const bool robot = input.TakeBool();
  const std::string_view text = input.TakeRestAsText();
  if (!robot) {
    config::OperatorConfig operator_config;
    if (LoadText(kOperatorDefaultsText, text, &operator_config)) CheckPrintsBack(operator_config);
    return 0;
  }
  config::RobotConfig robot_config;
  if (!LoadText(kRobotDefaultsText, text, &robot_config)) return 0;
  CheckPrintsBack(robot_config);
  try {
    handpick::robot::RobotController controller(robot_config, 1);
  } catch (const config::ConfigError& refused) {
    HANDPICK_FUZZ_CHECK(!refused.issues().empty(), "a refused configuration lists its issues");
  }
  return 0;
}
