# Hardware backends: the simulated joint bus, the joint bus factory and the tool drivers.
handpick_test(sim_joint_bus_test LABEL unit SANITIZE SOURCES sim_joint_bus_test.cc DEPS handpick_sim_bus)
handpick_test(sim_joint_bus_alloc_test LABEL unit SOURCES sim_joint_bus_alloc_test.cc
  DEPS handpick_sim_bus handpick_test_allocation_counter)
handpick_test(joint_bus_factory_test LABEL unit SANITIZE SOURCES joint_bus_factory_test.cc
  DEPS handpick_joint_bus_factory)
handpick_test(hardware_status_names_test LABEL unit SOURCES hardware_status_names_test.cc
  DEPS handpick_hardware_core handpick_tool_drivers)
handpick_test(tool_drivers_test LABEL unit SANITIZE SOURCES tool_drivers_test.cc DEPS handpick_tool_drivers)
handpick_test(linux_tool_outputs_test LABEL unit SANITIZE SOURCES linux_tool_outputs_test.cc
  DEPS handpick_tool_drivers)
handpick_test(hardware_config_validation_test LABEL unit SANITIZE SOURCES hardware_config_validation_test.cc
  DEPS handpick_sim_bus handpick_tool_drivers handpick_hardware_config_check)
# The Dynamixel backend (robot_server/hardware/dynamixel) and its tools.
add_subdirectory(dynamixel)
