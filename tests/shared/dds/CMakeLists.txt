# Tests of the DDS wire contract and layer: unit tests, in-process and two-process tests over
# real Cyclone DDS on loopback, and the latency floor benchmark.
handpick_light_command_line_files(dds_test_peer.cc)
add_executable(handpick_dds_test_peer dds_test_peer.cc)
target_include_directories(handpick_dds_test_peer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_dds_test_peer PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick_dds_test_peer PRIVATE handpick_dds)

handpick_test(dds_unit_test LABEL unit SANITIZE
  SOURCES sequence_gate_test.cc qos_test.cc wire_version_test.cc dds_flags_test.cc
          link_clock_test.cc cdr_normalizer_bounds_test.cc
  DEPS handpick_dds handpick_fuzz_support)

handpick_test(dds_layer_test LABEL integration SANITIZE TIMEOUT 180
  SOURCES dds_layer_test.cc
  DEPS handpick_dds_test_support)

handpick_test(dds_two_process_test LABEL integration SANITIZE TIMEOUT 300
  SOURCES dds_two_process_test.cc
  DEPS handpick_dds_test_support)
add_dependencies(dds_two_process_test handpick_dds_test_peer)

# Latency floor: the default suite skips it (label bench); the smoke run is one short second.
handpick_benchmark(handpick_dds_latency_floor
  SOURCES latency_floor.cc
  DEPS handpick_dds_test_support nlohmann_json::nlohmann_json
  SMOKE_ARGS --seconds 1 --domain 231 --dds-profile ${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml)
