// A look at the servo bus's serial device before opening it, so a missing adapter or a missing
// permission is one clear message instead of a retried open failure.
#pragma once

#include <optional>
#include <string>

namespace handpick::hardware::dynamixel {

// What keeps `device` from serving as the servo bus (missing, not a character device, no
// permission) and what to check; nullopt when it exists and this user may open it.
std::optional<std::string> SerialDeviceProblem(const std::string& device);

}  // namespace handpick::hardware::dynamixel
