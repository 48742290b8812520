# Hand sources: recordings (the shared real Leap data), scripted operator, recorder, factory,
# and the LeapC adapter against a scripted LeapC double: libLeapC.so built here, opened by the
# station's own loader (its control API is linked into the test, so both see one library).
add_library(handpick_leapc_fake SHARED leapc_fake/leapc_fake.cc)
set_target_properties(handpick_leapc_fake PROPERTIES OUTPUT_NAME LeapC)
target_include_directories(handpick_leapc_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/leapc_fake
  ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_leapc_fake PRIVATE ${HANDPICK_WARNINGS})

foreach(test recording_source_test recording_robustness_test scripted_operator_test
             hand_recorder_test leap_service_reader_test)
  handpick_test(${test} LABEL unit SANITIZE SOURCES ${test}.cc
    DEPS handpick_hand_sources nlohmann_json::nlohmann_json ZLIB::ZLIB)
endforeach()
# The factory brings in the WebSocket source (Boost.Beast): GCC job only, like shared/web's.
handpick_test(hand_source_factory_test LABEL unit SOURCES hand_source_factory_test.cc
  DEPS handpick_hand_source_factory)
handpick_test(leapc_source_test LABEL unit SANITIZE SOURCES leapc_source_test.cc
  DEPS handpick_hand_sources handpick_leapc_fake)
handpick_built_program_paths(leapc_source_test PRIVATE
  HANDPICK_LEAPC_FAKE_LIBRARY handpick_leapc_fake)

# The MCAP hand source against recordings made by handpick-monitor's recorder.
handpick_test(mcap_source_test LABEL unit SOURCES mcap_source_test.cc
  DEPS handpick_hand_sources handpick_recording)

# The Leap service's WebSocket source against a test Leap service (a real WebSocket server on
# the loopback interface) serving the shared recordings.
handpick_library(handpick_leap_test_service SOURCES leap_test_service.cc
  DEPS handpick_web handpick_hand_sources nlohmann_json::nlohmann_json)
handpick_test(leap_service_source_test LABEL integration TIMEOUT 120
  SOURCES leap_service_source_test.cc
  DEPS handpick_hand_source_factory handpick_leap_test_service handpick_hand handpick_config)
# The same, with the real operator_station program as the service's client.
handpick_test(leap_service_station_test LABEL integration TIMEOUT 180
  SOURCES leap_service_station_test.cc
  DEPS handpick_leap_test_service handpick_system_test_support)
add_dependencies(leap_service_station_test operator_station)
