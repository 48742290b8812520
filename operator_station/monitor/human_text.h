// A readable multi-line rendering of a sample's JSON (shared/wire/sample_json.h) for `echo`
// without --json: one "key: value" line per field, small objects inline, arrays of objects
// one element per line (a servo by its name: "waist", "gripper"; others by index). Pure.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace handpick::monitor {

// `title` is the first line ("joint_state arm1"); `fields` must be a JSON object.
// Ends with a newline.
std::string FormatHuman(std::string_view title, const nlohmann::json& fields);

// One value as text: strings unquoted (empty as ""), objects as "{k: v, ...}", arrays as
// "[a, b]"; numbers and booleans as in JSON.
std::string InlineText(const nlohmann::json& value);

}  // namespace handpick::monitor
