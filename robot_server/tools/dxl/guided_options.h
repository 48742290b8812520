// Options of handpick-dxl's guided commands (setup, calibrate).
#pragma once

#include <string>

namespace handpick::dxl_tool {

struct GuidedOptions {
  std::string output;        // calibrate: the configuration file to write
  double tolerance_mm = 20;  // calibrate: largest accepted forward-kinematics mismatch
};

}  // namespace handpick::dxl_tool
