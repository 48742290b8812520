// The virtual bus's text command language, shared by the control socket and in-process
// tests: "fault ID overload|overheat on|off", "silent ID on|off", "wrongid ID on|off",
// "delay ID 5ms|300us|0", "move ID TICKS", "plug N on|off", "corrupt P", "jump ID TICKS" (the
// next position reading off by TICKS), "reversed ID on|off" (the reading moves against the
// motion), "clear", "status".
#pragma once

#include <string>
#include <string_view>

#include "robot_server/tools/virtual_bus/virtual_servo_bus.h"

namespace handpick::hardware::dynamixel {

// Applies one command line to `bus`; returns "ok", a status report, or "error: …" saying why.
std::string ApplyFaultCommand(VirtualServoBus& bus, std::string_view line);

}  // namespace handpick::hardware::dynamixel
