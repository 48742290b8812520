# Tests of the Foxglove live view: pure protocol pieces, the bridge with fake clients, the URDF,
# and a real session (robot_server + scripted operator_station + handpick-monitor foxglove)
# checked by the official @foxglove/ws-protocol client in node.
handpick_test(foxglove_unit_test LABEL unit
  SOURCES foxglove_protocol_test.cc foxglove_bridge_test.cc robot_description_test.cc
  DEPS handpick_foxglove nlohmann_json::nlohmann_json)

# A real session checked by node (the official client); node's path is found at configure time.
find_program(HANDPICK_NODE node)
if(NOT HANDPICK_NODE)
  set(HANDPICK_NODE "")
endif()
handpick_test(foxglove_session_test LABEL integration TIMEOUT 400
  SOURCES foxglove_session_test.cc
  DEPS handpick_system_test_support handpick_web_test_client nlohmann_json::nlohmann_json)
target_compile_definitions(foxglove_session_test PRIVATE HANDPICK_NODE_PROGRAM="${HANDPICK_NODE}")
add_dependencies(foxglove_session_test robot_server operator_station handpick-monitor)

# Publish cost with N subscribers vs none, per-client rate and added latency (label bench).
handpick_benchmark(foxglove_fanout_bench
  SOURCES foxglove_fanout_bench.cc
  DEPS handpick_foxglove handpick_web_test_client CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  SMOKE_ARGS --clients 2 --messages 2000)
