# The operator_station program.
handpick_library(handpick_station
  SOURCES console_command_inbox.cc operator_commands.cc station_node.cc
  DEPS handpick_hand_sources handpick_hand handpick_dds handpick_stats handpick_app
       handpick_monitor_core handpick_console
       handpick_logging nlohmann_json::nlohmann_json)
handpick_program(operator_station SOURCES main.cc DEPS handpick_station)
