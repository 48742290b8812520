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
