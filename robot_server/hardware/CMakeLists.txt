# Hardware backends behind joint_bus_interface.h and the tool drivers.
handpick_library(handpick_hardware_core SOURCES bus_status.cc joint_servo_config.cc DEPS handpick_config)
foreach(dir dynamixel sim tool_drivers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# MakeJointBus: the backend servo_bus.backend names ("sim" or "dynamixel").
handpick_library(handpick_joint_bus_factory
  SOURCES joint_bus_factory.cc
  DEPS handpick_sim_bus handpick_dynamixel)

# The hardware rules checked at load time (robot_server, handpick-dxl).
handpick_library(handpick_hardware_config_check
  SOURCES hardware_config_validation.cc
  DEPS handpick_dynamixel handpick_sim_bus handpick_tool_drivers handpick_config)
