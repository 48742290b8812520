# handpick-virtual-bus: emulated Dynamixel servos on a pty (library for in-process tests too).
# pty_line_rate.cc includes <asm/termbits.h>, whose struct termios clashes with <termios.h>.
set_source_files_properties(pty_line_rate.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
handpick_library(handpick_virtual_bus
  SOURCES virtual_servo.cc virtual_servo_bus.cc fault_commands.cc virtual_bus_server.cc
          pty_line_rate.cc
  DEPS handpick_dynamixel_protocol handpick_sim_bus handpick_config fmt::fmt util Threads::Threads)

handpick_program(handpick-virtual-bus SOURCES main.cc DEPS handpick_virtual_bus handpick_app)
