handpick_test(robot_core_test LABEL unit SANITIZE
  SOURCES motion_limiter_test.cc target_validator_test.cc safety_supervisor_test.cc
          harvest_sequencer_test.cc joint_self_check_test.cc robot_controller_test.cc
  DEPS handpick_robot_core)
# Not under the sanitizers: the allocation counter replaces the global operator new.
handpick_test(self_check_alloc_test LABEL unit
  SOURCES self_check_alloc_test.cc
  DEPS handpick_robot_core handpick_test_allocation_counter)
