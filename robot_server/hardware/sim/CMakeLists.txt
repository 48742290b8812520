# The simulated joint bus (the default backend) and the joint bus factory.
handpick_library(handpick_sim_bus
  SOURCES servo_model.cc arm_gravity_model.cc sim_bus_config_validation.cc sim_joint_bus.cc
  DEPS handpick_hardware_core handpick_config)

