# The station's session logic with no middleware, terminal or threads (tested alone in
# tests/operator_station/station/), the wire conversion it and the node share, and the
# operator_station program.
handpick_library(handpick_station_core
  SOURCES station_core.cc station_wire.cc session_summary.cc operator_commands.cc
          self_check_line.cc
  DEPS handpick_idl handpick_dds handpick_wire handpick_hand handpick_stats nlohmann_json::nlohmann_json)
handpick_library(handpick_station
  SOURCES console_command_inbox.cc station_node.cc
  DEPS handpick_station_core handpick_hand_source_factory handpick_hand handpick_dds handpick_stats
       handpick_app handpick_thread_priority handpick_wire handpick_console
       handpick_logging nlohmann_json::nlohmann_json)
handpick_program(operator_station SOURCES main.cc DEPS handpick_station handpick_thread_priority)
