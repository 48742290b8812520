# Fuzz targets of every parser and validator of outside input (tests/fuzz/README.md).
# With HANDPICK_FUZZ=ON (clang-14, deploy/ci/sanitize.sh) each is a libFuzzer binary: the ctest
# `<target>` (label fuzz) fuzzes it for HANDPICK_FUZZ_SECONDS (default 30) from a copy of its
# seed corpus and fails on any crash, leak, timeout or sanitizer report; `<target>_replay`
# (label unit) runs the seed corpus once. Without it (the GCC build) each target is linked
# with a replay main, so `<target>_replay` runs the seed corpus in the normal suite too.
handpick_library(handpick_fuzz_support
  SOURCES cdr_sample.cc dynamixel_packet_checks.cc
  DEPS handpick_idl handpick_dynamixel_protocol)

set(HANDPICK_FUZZ_CORPUS_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(HANDPICK_FUZZ_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh)

# handpick_fuzz_target(NAME CORPUS dir SOURCES ... DEPS ...): NAME's seeds are corpus/<dir>/.
function(handpick_fuzz_target name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;DEPS" ${ARGN})
  set(corpus ${HANDPICK_FUZZ_CORPUS_ROOT}/${ARG_CORPUS})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PRIVATE handpick_fuzz_support ${ARG_DEPS})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  if(HANDPICK_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME ${name} COMMAND ${HANDPICK_FUZZ_RUNNER} $<TARGET_FILE:${name}> ${corpus}
                                  ${artifacts})
    # The run is bounded by HANDPICK_FUZZ_SECONDS; the timeout only catches a hung runner.
    handpick_test_environment(env ${name} fuzz)
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 900 ENVIRONMENT "${env}")
    add_test(NAME ${name}_replay COMMAND ${HANDPICK_FUZZ_RUNNER} --replay
                                         $<TARGET_FILE:${name}> ${corpus} ${artifacts})
  else()
    target_sources(${name} PRIVATE fuzz_replay_main.cc)
    target_link_libraries(${name} PRIVATE handpick_test_results)
    add_test(NAME ${name}_replay COMMAND ${name} ${corpus})
  endif()
  handpick_test_environment(env ${name}_replay unit)
  set_tests_properties(${name}_replay PROPERTIES LABELS "unit;sanitize" TIMEOUT 300
                                                ENVIRONMENT "${env}")
endfunction()

handpick_fuzz_target(fuzz_dynamixel_status CORPUS dynamixel_status
  SOURCES fuzz_dynamixel_status.cc DEPS handpick_dynamixel_protocol)
handpick_fuzz_target(fuzz_dynamixel_codec CORPUS dynamixel_codec
  SOURCES fuzz_dynamixel_codec.cc DEPS handpick_dynamixel_protocol)
handpick_fuzz_target(fuzz_leap_json CORPUS leap_json
  SOURCES fuzz_leap_json.cc DEPS handpick_hand_sources)
handpick_fuzz_target(fuzz_leap_service CORPUS leap_service
  SOURCES fuzz_leap_service.cc DEPS handpick_hand_sources)
handpick_fuzz_target(fuzz_ndjson_reader CORPUS ndjson_reader
  SOURCES fuzz_ndjson_reader.cc DEPS handpick_hand_sources)
handpick_fuzz_target(fuzz_config_text CORPUS config_text
  SOURCES fuzz_config_text.cc DEPS handpick_config handpick_robot_core)
handpick_fuzz_target(fuzz_robot_intake CORPUS robot_intake
  SOURCES fuzz_robot_intake.cc DEPS handpick_robot_node handpick_config handpick_dds)
handpick_fuzz_target(fuzz_station_telemetry CORPUS station_telemetry
  SOURCES fuzz_station_telemetry.cc DEPS handpick_monitor_core)

# Writes the DDS seed corpora (real samples serialised by Cyclone); run by hand after a change
# of the wire contract: fuzz_make_wire_corpus tests/fuzz/corpus
add_executable(fuzz_make_wire_corpus make_wire_corpus.cc)
target_include_directories(fuzz_make_wire_corpus PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_make_wire_corpus PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(fuzz_make_wire_corpus PRIVATE handpick_fuzz_support)
