#include "operator_station/station/self_check_line.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "shared/dds/text_field.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::station {
namespace {

// The self-check item names robot_server gives its joints (the arm's joint names).
constexpr std::array<std::string_view, 4> kJointItems = {"waist", "shoulder", "elbow",
                                                         "wrist_pitch"};

// By the value's IDL name: a hostile or newer robot's value outside the enum is "?", and the
// field is never loaded as the enum type (that would be undefined for such a value).
std::string_view ResultWord(std::string_view result_name) {
  if (result_name == "CHECK_PASSED") return "ok";
  if (result_name == "CHECK_FAILED") return "FAILED";
  if (result_name == "CHECK_RUNNING") return "running";
  if (result_name == "CHECK_NOT_RUN") return "-";
  return "?";
}

}  // namespace

std::string SelfCheckLine(const handpick_RobotStatus& status) {
  std::string line;
  bool any_result = false;
  const std::uint32_t count =
      std::min<std::uint32_t>(status.self_check_count, handpick_SELF_CHECK_ITEMS_MAX);
  for (std::uint32_t i = 0; i < count; ++i) {
    const handpick_SelfCheckItem& item = status.self_check[i];
    const auto known = std::find(kJointItems.begin(), kJointItems.end(), dds::TextOf(item.name));
    if (known == kJointItems.end()) continue;
    const std::string_view result = wire::SelfCheckResultName(item.result);
    any_result = any_result || result != "CHECK_NOT_RUN";
    line += line.empty() ? "check " : ", ";
    line += *known;
    line += ' ';
    line += ResultWord(result);
  }
  return any_result ? line : std::string();
}

}  // namespace handpick::station
