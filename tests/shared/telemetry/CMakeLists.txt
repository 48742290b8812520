# shared/telemetry: faults and video in Foxglove's schemas, the link transforms and the
# telemetry channels.
handpick_test(telemetry_test LABEL unit
  SOURCES foxglove_convert_test.cc link_transforms_test.cc telemetry_channels_test.cc
  DEPS handpick_telemetry handpick_config)
