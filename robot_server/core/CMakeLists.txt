# The robot's control logic with no middleware and no device I/O: intake checks, motion
# limiting, safety decisions, the harvest sequence. robot_server wires it to DDS and hardware.
handpick_library(handpick_robot_core
  SOURCES motion_limiter.cc target_validator.cc safety_supervisor.cc harvest_sequencer.cc
          feedback_monitor.cc joint_self_check.cc robot_controller.cc
  DEPS handpick_config handpick_kinematics handpick_hardware_core handpick_sim_bus Eigen3::Eigen)
