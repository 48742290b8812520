# MCAP (shared/mcap): the file format, and the recorder/replayer as processes against the
# @mcap/core reader (tests/js/mcap_validate.mjs).
handpick_test(mcap_file_test LABEL unit SANITIZE SOURCES mcap_file_test.cc DEPS handpick_mcap)
handpick_test(mcap_system_test LABEL integration COST 21 TIMEOUT 400
  SOURCES mcap_system_test.cc
  DEPS handpick_system_test_support handpick_mcap)
add_dependencies(mcap_system_test robot_server operator_station handpick-monitor)
handpick_benchmark(mcap_writer_bench SOURCES mcap_writer_bench.cc
  DEPS handpick_mcap handpick_telemetry handpick_config CLI11::CLI11 fmt::fmt
  SMOKE_ARGS --session-seconds 5)
