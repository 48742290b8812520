# handpick-virtual-bus: emulated Dynamixel servos on a pty (library for in-process tests too).
handpick_library(handpick_virtual_bus
  SOURCES virtual_servo.cc virtual_servo_bus.cc fault_commands.cc virtual_bus_server.cc
  DEPS handpick_dynamixel_protocol fmt::fmt util Threads::Threads)

handpick_program(handpick-virtual-bus SOURCES main.cc DEPS handpick_virtual_bus handpick_app)
