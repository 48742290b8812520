# Gripper, wrist twist and cutter drivers: simulated, or sysfs PWM + GPIO character device.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)

handpick_library(handpick_tool_drivers
  SOURCES tool_status.cc pwm_servo_mapping.cc tool_drivers_config_validation.cc tool_drivers.cc
          sim_tool_outputs.cc posix_sysfs_io.cc sysfs_pwm_channel.cc gpiod_output_line.cc
          linux_tool_outputs.cc tool_drivers_factory.cc
  DEPS handpick_config PkgConfig::GPIOD)
