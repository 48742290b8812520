#include "robot_server/hardware/tool_drivers/tool_drivers_interface.h"

namespace handpick::hardware {

std::string_view ToolStatusName(ToolStatus status) {
  switch (status) {
    case ToolStatus::kOk:
      return "ok";
    case ToolStatus::kWrongState:
      return "wrong lifecycle state";
    case ToolStatus::kInvalidArgument:
      return "invalid argument";
    case ToolStatus::kIoError:
      return "i/o error";
    case ToolStatus::kCutterTimeLimit:
      return "cutter time limit";
  }
  return "unknown";
}

}  // namespace handpick::hardware
