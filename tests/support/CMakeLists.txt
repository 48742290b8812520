# Test support shared by several suites: one home for the helpers every kind of test uses.
add_library(handpick_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(handpick_test_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_allocation_counter PRIVATE ${HANDPICK_WARNINGS})

# Starts programs (spawn.h) and runs a command-line program to completion with stdout and
# stderr captured apart.
add_library(handpick_test_process_run STATIC spawn.cc process_run.cc)
target_include_directories(handpick_test_process_run PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_process_run PRIVATE ${HANDPICK_WARNINGS})

# Where a program of this build is (tests/support/built_program.h).
add_library(handpick_test_built_program STATIC built_program.cc)
target_include_directories(handpick_test_built_program PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_built_program PRIVATE ${HANDPICK_WARNINGS})

# The main of every GoogleTest program (handpick_test): records each test's outcome and exits
# with ctest's skip code when a test skipped, so a skip is never counted as a pass.
add_library(handpick_test_results STATIC test_results.cc)
target_include_directories(handpick_test_results PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_results PRIVATE ${HANDPICK_WARNINGS})
add_library(handpick_test_main STATIC test_main.cc)
target_compile_options(handpick_test_main PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick_test_main PUBLIC handpick_test_results GTest::gtest)

# The DDS test environment (a block of domains per test process, the loopback profile) and
# child processes whose output the test reads.
handpick_library(handpick_dds_test_support
  SOURCES child_process.cc dds_test_env.cc
  DEPS handpick_dds handpick_test_process_run)
handpick_built_program_paths(handpick_dds_test_support PRIVATE
  HANDPICK_DDS_TEST_PEER handpick_dds_test_peer)

# Blocking HTTP and WebSocket clients: the console, dashboard, Foxglove and web server tests.
handpick_library(handpick_web_test_client SOURCES web_test_client.cc DEPS handpick_web)

# The programs started as processes on a test domain (robot_server, operator_station,
# handpick-monitor, the virtual bus), FreePort, and an observer of every robot's samples.
handpick_library(handpick_process_test_support
  SOURCES robot_observer.cc system_launch.cc
  DEPS handpick_dds_test_support handpick_config handpick_app handpick_wire GTest::gtest
       nlohmann_json::nlohmann_json)
handpick_built_program_paths(handpick_process_test_support PRIVATE
  HANDPICK_ROBOT_SERVER_PROGRAM robot_server
  HANDPICK_OPERATOR_STATION_PROGRAM operator_station
  HANDPICK_MONITOR_PROGRAM handpick-monitor
  HANDPICK_VIRTUAL_BUS_PROGRAM handpick-virtual-bus
  HANDPICK_TARGET_INJECTOR_PROGRAM system_target_injector)

# Runs a program with its stdin on a pipe, to answer its prompts (guided commands).
add_library(handpick_test_interactive_process STATIC interactive_process.cc)
target_include_directories(handpick_test_interactive_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_interactive_process PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick_test_interactive_process PUBLIC handpick_test_process_run)
