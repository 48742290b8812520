# Load and soak benchmarks (issue 6) over the real programs on loopback DDS: 1 kHz targets for
# minutes (robot RSS growth, control-loop period) and N monitors subscribed vs none (loop
# period and end-to-end p99 ratio). Label bench: the default suite skips them; the smoke runs
# take seconds.
handpick_library(handpick_soak_support
  SOURCES rss_series.cc loop_jitter_meter.cc soak_session.cc soak_report.cc
  DEPS handpick_system_test_support handpick_stats fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(handpick_soak_support PRIVATE
  HANDPICK_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
if(NOT HANDPICK_BUILD_BENCHMARKS)
  set_target_properties(handpick_soak_support PROPERTIES EXCLUDE_FROM_ALL ON)  # benchmarks only
endif()

handpick_benchmark(handpick_soak
  SOURCES soak_memory_bench.cc
  DEPS handpick_soak_support CLI11::CLI11
  SMOKE_ARGS --seconds 5 --warmup 3)
add_dependencies(handpick_soak robot_server operator_station)

handpick_benchmark(handpick_soak_monitors
  SOURCES soak_monitors_bench.cc
  DEPS handpick_soak_support CLI11::CLI11
  SMOKE_ARGS --seconds 3 --warmup 2 --monitors 3)
add_dependencies(handpick_soak_monitors robot_server operator_station handpick-monitor)
