# Hand sources of the operator station: recording replay, scripted operator, LeapC device
# (when the Ultraleap SDK is installed), the recorder, and the factory choosing among them.
# tests/sources/ compiles leapc_source.cc against a LeapC test double, so it builds everywhere.
find_package(LeapSDK 5 QUIET)

set(HAND_SOURCE_FILES
  frame_pacer.cc
  ndjson_line_reader.cc
  leap_json_decoder.cc
  leap_json_encoder.cc
  recording_source.cc
  scripted_plan.cc
  scripted_operator.cc
  hand_recorder.cc
  mcap_source.cc
  hand_source_factory.cc
)
set(HAND_SOURCE_DEPS handpick_config handpick_logging Eigen3::Eigen nlohmann_json::nlohmann_json
    ZLIB::ZLIB Threads::Threads handpick_mcap handpick_telemetry_proto)
if(LeapSDK_FOUND)
  # The device adapter alone, so tests can link the same source against the LeapC double.
  handpick_library(handpick_leapc_device SOURCES leapc_source.cc
    DEPS handpick_logging Eigen3::Eigen LeapSDK::LeapC)
  list(APPEND HAND_SOURCE_DEPS handpick_leapc_device)
  message(STATUS "handpick: LeapC SDK found, building the Leap device source")
endif()

handpick_library(handpick_hand_sources SOURCES ${HAND_SOURCE_FILES} DEPS ${HAND_SOURCE_DEPS})
if(LeapSDK_FOUND)
  target_compile_definitions(handpick_hand_sources PUBLIC HANDPICK_HAVE_LEAPC=1)
endif()
# The adapter's source, for the test build against the LeapC double.
set(HANDPICK_LEAPC_SOURCE_FILE ${CMAKE_CURRENT_SOURCE_DIR}/leapc_source.cc CACHE INTERNAL "")
