# Dynamixel servo layer: protocol codecs (pure), control tables, serial port, joint bus.
handpick_library(handpick_dynamixel_protocol
  SOURCES protocol.cc checksum.cc packet_codec.cc stream_decoder.cc instructions.cc
          control_table.cc)

handpick_library(handpick_dynamixel
  SOURCES serial_port.cc serial_baud.cc transceiver.cc servo_access.cc servo_channels.cc
          dynamixel_joint_bus.cc
  DEPS handpick_dynamixel_protocol handpick_hardware_core handpick_config handpick_logging)
