#include "operator_station/monitor/human_text.h"

#include <cstddef>

#include "shared/wire/sample_json.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::monitor {
namespace {

constexpr std::string_view kIndent = "  ";

bool IsArrayOfObjects(const nlohmann::json& value) {
  return value.is_array() && !value.empty() && value.front().is_object();
}

// What element `i` of the array `key` is called: the servo of JointState's joints[] and
// tools[] ("waist", "gripper"), otherwise its index ("[2]").
std::string ElementLabel(const std::string& key, std::size_t i) {
  const std::string_view servo = key == "joints"  ? wire::JointSlotName(i)
                                 : key == "tools" ? wire::ToolSlotName(i)
                                                  : std::string_view();
  return servo.empty() ? "[" + std::to_string(i) + "]" : std::string(servo);
}

// "  joints:\n    waist {...}\n    shoulder {...}\n"
std::string ArrayLines(const std::string& key, const nlohmann::json& array) {
  std::string text = std::string(kIndent) + key + ":\n";
  for (std::size_t i = 0; i < array.size(); ++i) {
    text += std::string(kIndent) + std::string(kIndent) + ElementLabel(key, i) + " " +
            InlineText(array[i]) + "\n";
  }
  return text;
}

}  // namespace

std::string InlineText(const nlohmann::json& value) {
  if (value.is_string()) {
    const auto& text = value.get_ref<const std::string&>();
    return text.empty() ? "\"\"" : text;
  }
  if (value.is_object()) {
    std::string text = "{";
    for (const auto& [key, item] : value.items()) {
      if (text.size() > 1) text += ", ";
      text += key + ": " + InlineText(item);
    }
    return text + "}";
  }
  if (value.is_array()) {
    std::string text = "[";
    for (const auto& item : value) {
      if (text.size() > 1) text += ", ";
      text += InlineText(item);
    }
    return text + "]";
  }
  return wire::ToJsonLine(value);
}

std::string FormatHuman(std::string_view title, const nlohmann::json& fields) {
  std::string text = std::string(title) + "\n";
  for (const auto& [key, value] : fields.items()) {
    if (IsArrayOfObjects(value)) {
      text += ArrayLines(key, value);
    } else {
      text += std::string(kIndent) + key + ": " + InlineText(value) + "\n";
    }
  }
  return text;
}

}  // namespace handpick::monitor
