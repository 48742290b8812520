# handpick-dxl: Dynamixel set-up tool (scan, ping, info, read, write, set-id, set-baud, ...).
handpick_program(handpick-dxl SOURCES main.cc
  DEPS handpick_dynamixel handpick_app handpick_config nlohmann_json::nlohmann_json)
