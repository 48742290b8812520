# shared/telemetry: the protobuf mirrors' conversions (every field, both ways), the link
# transforms and the telemetry channels.
handpick_test(telemetry_test LABEL unit
  SOURCES telemetry_convert_test.cc link_transforms_test.cc telemetry_channels_test.cc
  DEPS handpick_telemetry handpick_config handpick_hardening_support)
