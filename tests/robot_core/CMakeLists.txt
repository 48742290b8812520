handpick_test(robot_core_test LABEL unit SANITIZE
  SOURCES motion_limiter_test.cc target_validator_test.cc safety_supervisor_test.cc
          harvest_sequencer_test.cc joint_self_check_test.cc robot_controller_test.cc
  DEPS handpick_robot_core)
