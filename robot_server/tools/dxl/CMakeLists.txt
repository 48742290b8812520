# handpick-dxl: Dynamixel set-up tool (scan, ping, info, read, write, set-id, set-baud, setup,
# calibrate, ...). The checks and the calibration arithmetic are a library for unit tests.
handpick_library(handpick_dxl_tool
  SOURCES dxl_bus.cc write_check.cc prompt.cc servo_changes.cc commands.cc joint_calibration.cc
          setup_command.cc calibrate_command.cc
  DEPS handpick_dynamixel handpick_hardware_config_check handpick_kinematics handpick_app
       handpick_config nlohmann_json::nlohmann_json CLI11::CLI11)
handpick_program(handpick-dxl SOURCES main.cc DEPS handpick_dxl_tool)
