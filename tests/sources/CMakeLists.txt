# Hand sources: recordings (the shared real Leap data), scripted operator, recorder, factory,
# and the LeapC adapter compiled against a scripted LeapC double.
add_library(handpick_leapc_fake STATIC leapc_fake/leapc_fake.cc)
target_include_directories(handpick_leapc_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/leapc_fake)
target_compile_options(handpick_leapc_fake PRIVATE ${HANDPICK_WARNINGS})

handpick_library(handpick_leapc_on_fake SOURCES ${HANDPICK_LEAPC_SOURCE_FILE}
  DEPS handpick_leapc_fake handpick_logging Eigen3::Eigen)

foreach(test recording_source_test recording_robustness_test scripted_operator_test
             hand_recorder_test hand_source_factory_test)
  handpick_test(${test} LABEL unit SANITIZE SOURCES ${test}.cc
    DEPS handpick_hand_sources nlohmann_json::nlohmann_json ZLIB::ZLIB)
endforeach()
handpick_test(leapc_source_test LABEL unit SANITIZE SOURCES leapc_source_test.cc DEPS handpick_leapc_on_fake)
