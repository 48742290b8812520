# The robot_server program: the controller wired to DDS and the hardware.
handpick_library(handpick_robot_node
  SOURCES robot_node.cc wire_conversion.cc pick_journal.cc journal_writer.cc startup_position.cc
          operator_link_timing.cc
  DEPS handpick_robot_core handpick_dds handpick_joint_bus_factory handpick_tool_drivers
       handpick_app handpick_thread_priority handpick_logging handpick_harvest_log Threads::Threads)
handpick_program(robot_server SOURCES main.cc
  DEPS handpick_robot_node handpick_hardware_config_check handpick_thread_priority)
