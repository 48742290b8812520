# Tests of robot_server's own pieces (robot_server/server) apart from the controller
# (tests/robot_server/core) and the whole process (tests/system, tests/faults).
handpick_test(robot_server_unit_test LABEL unit SANITIZE
  SOURCES operator_link_timing_test.cc
  DEPS handpick_robot_node)
# The crash-safe pick journal, kill -9 at any moment included.
handpick_test(pick_journal_test LABEL fault SANITIZE
  SOURCES pick_journal_test.cc
  DEPS handpick_robot_node)
