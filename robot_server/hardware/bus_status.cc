#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::hardware {

std::string_view BusStatusName(BusStatus status) {
  switch (status) {
    case BusStatus::kOk: return "ok";
    case BusStatus::kTimeout: return "timeout";
    case BusStatus::kCorrupt: return "corrupt reply";
    case BusStatus::kServoError: return "servo error";
    case BusStatus::kWrongState: return "wrong lifecycle state";
    case BusStatus::kInvalidArgument: return "invalid argument";
    case BusStatus::kIoError: return "i/o error";
    case BusStatus::kNotFound: return "servo not found";
  }
  return "unknown";
}

}  // namespace handpick::hardware
