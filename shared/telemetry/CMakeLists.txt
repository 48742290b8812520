# Telemetry for recorders and viewers: Foxglove's well-known schemas (proto/foxglove) and the
# wire's samples in them, link transforms from FK, the channel catalog and the DDS tap that
# recorders (MCAP) and the Foxglove bridge share. The wire types' own protobuf mirrors are part
# of the contract, in shared/wire.
handpick_proto_library(handpick_foxglove_proto ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)

handpick_library(handpick_telemetry NO_UNITY
  SOURCES
    descriptor_set.cc
    foxglove_convert.cc
    link_transforms.cc
    telemetry_channels.cc
    telemetry_tap.cc
  DEPS handpick_foxglove_proto handpick_proto_mirror handpick_kinematics handpick_dds
       handpick_idl handpick_wire)
