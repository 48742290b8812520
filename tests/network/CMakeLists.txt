# Network fault tests (issue 6): the operator station and the robot server in two network
# namespaces joined by a veth pair, Wi-Fi unicast DDS profile, the link impaired with iptables
# (random loss, cuts) and handpick-netem-delay (NFQUEUE delay; this kernel has no netem).
# They need root (CI runs as root) and skip with the reason otherwise.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETFILTER_QUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue)

handpick_library(handpick_held_packet_queue SOURCES held_packet_queue.cc)

# The project's own netem delay stand-in; a test tool, not installed.
handpick_light_command_line_files(nfqueue_delay.cc)
add_executable(handpick-netem-delay nfqueue_delay.cc)
target_include_directories(handpick-netem-delay PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(handpick-netem-delay PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick-netem-delay PRIVATE handpick_held_packet_queue
  PkgConfig::NETFILTER_QUEUE CLI11::CLI11)

handpick_library(handpick_network_test_support
  SOURCES host_command.cc namespace_pair.cc link_impairment.cc namespace_launch.cc
          monitor_feed.cc joint_state_json.cc
  DEPS handpick_system_test_support handpick_held_packet_queue nlohmann_json::nlohmann_json)
handpick_built_program_paths(handpick_network_test_support PRIVATE
  HANDPICK_NETEM_DELAY_PROGRAM handpick-netem-delay)

handpick_test(held_packet_queue_test LABEL unit SANITIZE
  SOURCES held_packet_queue_test.cc
  DEPS handpick_held_packet_queue)

# The two-host tests mostly wait on links and timers: their cases run as parallel shards.
handpick_test(network_fault_test LABEL fault COST 50 TIMEOUT 400 SHARDS 4
  SOURCES network_fault_test.cc
  DEPS handpick_network_test_support)
add_dependencies(network_fault_test handpick-netem-delay robot_server operator_station
  handpick-monitor)
# The lossy-link session 20 times in a row (issue 20): one line per session and the totals of
# what went wrong (stale target, missed pick, double-applied command, fault). About 15 minutes.
if(HANDPICK_BUILD_BENCHMARKS)
  add_test(NAME network_lossy_twenty_runs COMMAND network_fault_test --gtest_color=no
    --gtest_filter=NetworkFaultTest.TwentyPercentLossAndDelayKeepTrackingAndDeliverEveryCommandOnce)
  handpick_test_environment(lossy_runs_env network_lossy_twenty_runs bench)
  set_tests_properties(network_lossy_twenty_runs PROPERTIES LABELS bench TIMEOUT 3600
    SKIP_RETURN_CODE 77 ENVIRONMENT "${lossy_runs_env};HANDPICK_LOSSY_RUNS=20")
endif()

handpick_test(two_clocks_test LABEL fault COST 45 TIMEOUT 600 SHARDS 2
  SOURCES two_clocks_test.cc
  DEPS handpick_network_test_support)
add_dependencies(two_clocks_test robot_server operator_station handpick-monitor)
