# The browser console: its state model, command parsing, page and station inbox (unit), the
# service over a real WebSocket on a test DDS domain (integration), and Chromium driven by
# playwright-core against robot_server + operator_station + handpick-monitor dashboard (browser).
handpick_test(console_unit_test LABEL unit
  SOURCES console_state_test.cc console_command_test.cc camera_view_test.cc
  DEPS handpick_console handpick_station)

handpick_test(console_service_test LABEL integration
  SOURCES console_service_test.cc
  DEPS handpick_console handpick_web_test_client handpick_dds_test_support)

handpick_test(console_browser_test LABEL browser TIMEOUT 300
  SOURCES console_browser_test.cc
  DEPS handpick_system_test_support)
add_dependencies(console_browser_test robot_server operator_station handpick-monitor)

# The console's lock against real processes: foreign origins, missing, wrong and old tokens, a
# flood, and the HTTPS-only bind beyond loopback; the robot's side checked over DDS.
handpick_test(console_access_test LABEL security TIMEOUT 300
  SOURCES console_access_test.cc
  DEPS handpick_system_test_support handpick_web_test_client handpick_test_process_run)
add_dependencies(console_access_test robot_server operator_station)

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
