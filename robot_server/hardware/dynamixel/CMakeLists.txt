# Dynamixel servo layer: protocol codecs (pure), control tables, serial port, joint bus.
handpick_library(handpick_dynamixel_protocol
  SOURCES protocol.cc checksum.cc packet_codec.cc stream_decoder.cc instructions.cc
          control_table.cc)

# serial_baud.cc includes <asm/termbits.h>, whose struct termios clashes with <termios.h>.
set_source_files_properties(serial_baud.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
handpick_library(handpick_dynamixel
  SOURCES serial_port.cc serial_baud.cc serial_device_check.cc transceiver.cc servo_access.cc
          servo_channels.cc
          dynamixel_joint_bus.cc
  DEPS handpick_dynamixel_protocol handpick_hardware_core handpick_config handpick_logging)
