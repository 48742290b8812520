# Tests of handpick-monitor: pure units of handpick_monitor_core, the command line in-process,
# and real processes over real DDS on loopback (monitor_test_publisher -> handpick-monitor).
handpick_test(monitor_unit_test LABEL unit
  SOURCES
    harvest_figures_test.cc
    human_text_test.cc
    monitor_cli_test.cc
    monitor_qos_test.cc
    stats_collector_test.cc
    status_board_test.cc
    target_latency_tracker_test.cc
  DEPS handpick_monitor)

handpick_light_command_line_files(monitor_test_publisher.cc)
add_executable(monitor_test_publisher monitor_test_publisher.cc)
target_include_directories(monitor_test_publisher PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(monitor_test_publisher PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(monitor_test_publisher PRIVATE handpick_dds CLI11::CLI11)

# Reuses tests/support's ChildProcess and loopback test environment (domain + tag per process).
handpick_test(monitor_integration_test LABEL integration TIMEOUT 300
  SOURCES monitor_integration_test.cc
  DEPS handpick_dds_test_support handpick_test_process_run nlohmann_json::nlohmann_json)
handpick_built_program_paths(monitor_integration_test PRIVATE
  HANDPICK_MONITOR_PROGRAM handpick-monitor
  HANDPICK_MONITOR_TEST_PUBLISHER monitor_test_publisher)
add_dependencies(monitor_integration_test handpick-monitor monitor_test_publisher)

# `handpick-monitor report` on a synthetic 10-hour day: figures against SQL, the page in
# headless Chromium (playwright-core), CSV, bad input.
handpick_test(harvest_report_test LABEL integration TIMEOUT 300
  SOURCES harvest_report_test.cc synthetic_harvest_day.cc
  DEPS handpick_harvest_log handpick_test_process_run nlohmann_json::nlohmann_json)
handpick_built_program_paths(harvest_report_test PRIVATE
  HANDPICK_MONITOR_PROGRAM handpick-monitor)
add_dependencies(harvest_report_test handpick-monitor)

# The harvest log's write rate (writer thread against direct commits) and the report's cost
# (against reading the rows) on a synthetic day.
handpick_benchmark(harvest_report_bench
  SOURCES harvest_report_bench.cc synthetic_harvest_day.cc
  DEPS handpick_harvest_report CLI11::CLI11 fmt::fmt
  SMOKE_ARGS --hours 1 --rows 2000)

# The Foxglove bridge of handpick-monitor (operator_station/monitor/foxglove).
add_subdirectory(foxglove)
