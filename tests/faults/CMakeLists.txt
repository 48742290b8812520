# Fault tests (label fault): the servo-fault policy in-process, and real
# processes (robot_server on handpick-virtual-bus over a pty, operator_station, handpick-monitor)
# killed, restarted and fed servo faults through the virtual bus's control socket.
handpick_test(faults_unit_test LABEL fault SANITIZE
  SOURCES servo_fault_policy_test.cc
  DEPS handpick_robot_node)

handpick_library(handpick_fault_test_support
  SOURCES fault_rig.cc
  DEPS handpick_system_test_support handpick_dynamixel handpick_config)

handpick_test(faults_servo_test LABEL fault COST 16 TIMEOUT 600
  SOURCES servo_fault_test.cc
  DEPS handpick_fault_test_support)
add_dependencies(faults_servo_test robot_server handpick-virtual-bus)

handpick_test(faults_process_test LABEL fault COST 26 TIMEOUT 600
  SOURCES process_fault_test.cc
  DEPS handpick_fault_test_support)
add_dependencies(faults_process_test robot_server operator_station handpick-monitor handpick-virtual-bus)

handpick_test(faults_self_check_test LABEL fault COST 8 TIMEOUT 300
  SOURCES self_check_process_test.cc
  DEPS handpick_fault_test_support)
add_dependencies(faults_self_check_test robot_server handpick-virtual-bus)

# robot_server SIGKILLed around each phase change of a pick and restarted: the journal holds a
# whole record no older than one phase and the restart reports exactly that. CI runs five kill
# points; the bench test faults_journal_kill_sweep runs every phase change at eight offsets.
handpick_test(faults_journal_kill_test LABEL fault COST 30 TIMEOUT 600
  SOURCES journal_kill_test.cc
  DEPS handpick_fault_test_support handpick_robot_node)
add_dependencies(faults_journal_kill_test robot_server operator_station handpick-virtual-bus)
if(HANDPICK_BUILD_BENCHMARKS)
  add_test(NAME faults_journal_kill_sweep COMMAND faults_journal_kill_test --gtest_color=no)
  handpick_test_environment(journal_sweep_env faults_journal_kill_sweep bench)
  set_tests_properties(faults_journal_kill_sweep PROPERTIES LABELS bench TIMEOUT 1200
    SKIP_RETURN_CODE 77 ENVIRONMENT "${journal_sweep_env};HANDPICK_JOURNAL_SWEEP=full")
endif()
