# System tests: robot_server, operator_station, handpick-monitor and handpick-virtual-bus as
# real processes over real Cyclone DDS on loopback (a domain per test case), and the
# end-to-end latency benchmark (hand frame captured -> goal written to the servo bus).
set(HANDPICK_SYSTEM_PROGRAMS robot_server operator_station handpick-monitor handpick-virtual-bus
    system_target_injector)

# The motion checks and the target injector of these tests, over tests/support's launchers.
handpick_library(handpick_system_test_support
  SOURCES motion_checks.cc target_injector.cc
  DEPS handpick_process_test_support)

handpick_light_command_line_files(target_injector_main.cc)
add_executable(system_target_injector target_injector_main.cc)
target_include_directories(system_target_injector PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(system_target_injector PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(system_target_injector PRIVATE handpick_system_test_support CLI11::CLI11)

handpick_test(system_session_test LABEL integration COST 45 TIMEOUT 400
  SOURCES system_session_test.cc
  DEPS handpick_system_test_support handpick_test_process_run)
add_dependencies(system_session_test ${HANDPICK_SYSTEM_PROGRAMS})

handpick_test(system_safety_test LABEL integration COST 38 TIMEOUT 400
  SOURCES system_safety_test.cc
  DEPS handpick_system_test_support)
add_dependencies(system_safety_test ${HANDPICK_SYSTEM_PROGRAMS})

# End-to-end latency at 120 frames/s against the bare DDS floor measured in the same run.
handpick_benchmark(handpick_system_latency
  SOURCES system_latency_bench.cc
  DEPS handpick_system_test_support handpick_camera_test_rig CLI11::CLI11 fmt::fmt
  SMOKE_ARGS --seconds 4 --floor-seconds 1)
handpick_built_program_paths(handpick_system_latency PRIVATE
  HANDPICK_LATENCY_FLOOR_PROGRAM handpick_dds_latency_floor
  HANDPICK_CAMERA_PROGRAM handpick-camera)
target_compile_definitions(handpick_system_latency PRIVATE
  HANDPICK_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
add_dependencies(handpick_system_latency ${HANDPICK_SYSTEM_PROGRAMS} handpick_dds_latency_floor
  handpick-camera)

# --realtime-priority reaches Cyclone's receive threads and not the console's.
handpick_test(realtime_priority_test LABEL integration COST 8 TIMEOUT 120
  SOURCES realtime_priority_test.cc
  DEPS handpick_system_test_support handpick_thread_priority)
add_dependencies(realtime_priority_test robot_server operator_station)
