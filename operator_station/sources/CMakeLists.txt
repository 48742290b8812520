# Hand sources of the operator station: recording replay, scripted operator, LeapC device
# (libLeapC.so opened at run time: every build has it, the SDK is not needed to build), the
# recorder, the Leap service's message reader, and what the configuration means. The factory
# and the Leap service's WebSocket source (Boost.Beast) are a library of their own, so the
# offline tools and the sanitizer job's tests of the rest do not compile Beast.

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
  hand_source_config.cc
  leap_service_url.cc
  leap_service_reader.cc
  leapc_library.cc
  leapc_source.cc
)
set(HAND_SOURCE_DEPS handpick_config handpick_logging Eigen3::Eigen nlohmann_json::nlohmann_json
    ZLIB::ZLIB Threads::Threads handpick_mcap handpick_wire_proto ${CMAKE_DL_LIBS})

handpick_library(handpick_hand_sources SOURCES ${HAND_SOURCE_FILES} DEPS ${HAND_SOURCE_DEPS})

handpick_library(handpick_hand_source_factory
  SOURCES leap_service_link.cc leap_service_source.cc hand_source_factory.cc
  DEPS handpick_hand_sources handpick_web)
