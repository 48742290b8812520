# Arm kinematics: D-H model from the config, forward kinematics, closed-form IK with the
# seed's four-step selection. Pure math (Eigen), no I/O.
handpick_library(handpick_kinematics
  SOURCES joint_vector.cc arm_model.cc arm_config_validation.cc ik_result.cc
          inverse_kinematics.cc
  DEPS handpick_config Eigen3::Eigen fmt::fmt)
