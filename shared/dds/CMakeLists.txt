find_package(OpenSSL REQUIRED)  # DDS Security diagnosis (security_diagnosis.cc)
# handpick_dds: the typed RAII C++ layer over Cyclone DDS's C API (see README.md).
handpick_library(handpick_dds
  SOURCES
    dds_flags.cc
    endpoint.cc
    listener.cc
    participant.cc
    qos.cc
    security_diagnosis.cc
    security_files.cc
    security_identity_registry.cc
    security_participant.cc
    security_refusal_log.cc
    link_clock.cc
    sequence_gate.cc
    status.cc
    wait_set.cc
    wire_version.cc
  DEPS handpick_idl handpick_wire_topics handpick_logging CycloneDDS::ddsc CLI11::CLI11 fmt::fmt OpenSSL::Crypto)
