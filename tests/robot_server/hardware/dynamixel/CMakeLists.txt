# Dynamixel layer: codecs and control tables (unit), the real serial driver against the
# virtual bus over a pty and the set-up tool against the virtual bus program (integration).
handpick_test(dynamixel_protocol_test LABEL unit SANITIZE
  SOURCES protocol_codec_test.cc control_table_test.cc
  DEPS handpick_dynamixel_protocol)
handpick_test(dynamixel_decoder_robustness_test LABEL unit SANITIZE
  SOURCES decoder_robustness_test.cc
  DEPS handpick_dynamixel_protocol)
handpick_test(dynamixel_bring_up_test LABEL unit SANITIZE
  SOURCES bring_up_sequence_test.cc
  DEPS handpick_dynamixel handpick_virtual_bus)
handpick_test(dynamixel_joint_bus_test LABEL integration SANITIZE
  SOURCES dynamixel_joint_bus_test.cc
  DEPS handpick_dynamixel handpick_virtual_bus handpick_test_allocation_counter TIMEOUT 300)
handpick_test(dynamixel_dxl_tool_test LABEL integration SANITIZE
  SOURCES dxl_tool_test.cc
  DEPS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(dynamixel_dxl_tool_test handpick-dxl handpick-virtual-bus)

handpick_benchmark(dynamixel_cycle_benchmark
  SOURCES cycle_benchmark.cc
  DEPS handpick_dynamixel handpick_virtual_bus benchmark::benchmark
  SMOKE_ARGS --benchmark_min_time=0.2)
# handpick-dxl's refusals, confirmations, setup and calibrate against the virtual bus program.
handpick_test(dynamixel_dxl_safety_test LABEL integration
  SOURCES dxl_safety_test.cc
  DEPS handpick_test_process_run handpick_test_interactive_process handpick_test_built_program
  TIMEOUT 600)
add_dependencies(dynamixel_dxl_safety_test handpick-dxl handpick-virtual-bus robot_server)
handpick_test(dynamixel_dxl_checks_test LABEL unit SANITIZE
  SOURCES dxl_checks_test.cc
  DEPS handpick_dxl_tool)
handpick_test(dynamixel_virtual_bus_wiring_test LABEL unit SANITIZE
  SOURCES virtual_bus_wiring_test.cc
  DEPS handpick_virtual_bus)
handpick_test(dynamixel_noisy_line_test LABEL integration SANITIZE
  SOURCES noisy_line_test.cc
  DEPS handpick_dynamixel handpick_virtual_bus TIMEOUT 300)
