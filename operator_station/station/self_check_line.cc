#include "operator_station/station/self_check_line.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "shared/dds/text_field.h"

namespace handpick::station {
namespace {

// The self-check item names robot_server gives its joints (the arm's joint names).
constexpr std::array<std::string_view, 4> kJointItems = {"waist", "shoulder", "elbow",
                                                         "wrist_pitch"};

std::string_view ResultWord(handpick_SelfCheckResult result) {
  switch (result) {
    case handpick_CHECK_PASSED:
      return "ok";
    case handpick_CHECK_FAILED:
      return "FAILED";
    case handpick_CHECK_RUNNING:
      return "running";
    case handpick_CHECK_NOT_RUN:
      return "-";
  }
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
    any_result = any_result || item.result != handpick_CHECK_NOT_RUN;
    line += line.empty() ? "check " : ", ";
    line += *known;
    line += ' ';
    line += ResultWord(item.result);
  }
  return any_result ? line : std::string();
}

}  // namespace handpick::station
