# The browser console: its state model, command parsing, page and station inbox (unit), the
# service over a real WebSocket on a test DDS domain (integration), and Chromium driven by
# playwright-core against robot_server + operator_station + handpick-monitor dashboard (browser).
handpick_test(console_unit_test LABEL unit
  SOURCES console_state_test.cc console_command_test.cc
  DEPS handpick_console handpick_station)

handpick_library(handpick_console_test_support
  SOURCES ws_test_client.cc
  DEPS handpick_web)

handpick_test(console_service_test LABEL integration
  SOURCES console_service_test.cc
  DEPS handpick_console handpick_console_test_support handpick_dds_test_support)

handpick_test(console_browser_test LABEL browser TIMEOUT 300
  SOURCES console_browser_test.cc
  DEPS handpick_system_test_support)
add_dependencies(console_browser_test robot_server operator_station handpick-monitor)

# The console's cost on the station (latency, CPU) with N browser pages against none.
handpick_benchmark(console_load_bench
  SOURCES console_load_bench.cc
  DEPS handpick_system_test_support CLI11::CLI11 fmt::fmt
  SMOKE_ARGS --seconds 15 --pages 1)
target_compile_definitions(console_load_bench PRIVATE
  HANDPICK_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
add_dependencies(console_load_bench robot_server operator_station)

handpick_test(console_station_port_test LABEL integration
  SOURCES console_station_port_test.cc
  DEPS handpick_system_test_support handpick_console)
add_dependencies(console_station_port_test operator_station)
