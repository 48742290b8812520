# handpick_dds: the typed RAII C++ layer over Cyclone DDS's C API (see README.md).
handpick_library(handpick_dds
  SOURCES
    dds_flags.cc
    endpoint.cc
    listener.cc
    participant.cc
    qos.cc
    sequence_gate.cc
    status.cc
    wait_set.cc
    wire_version.cc
  DEPS handpick_idl CycloneDDS::ddsc CLI11::CLI11 fmt::fmt)
