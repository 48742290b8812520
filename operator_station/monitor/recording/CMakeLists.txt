# MCAP recording and replay of the DDS domain: `handpick-monitor record` / `replay`
# (registered in operator_station/monitor/monitor_cli.cc).
handpick_library(handpick_recording NO_UNITY
  SOURCES
    mcap_recorder.cc
    record_command.cc
    recording_cli.cc
    replay_command.cc
    telemetry_publisher.cc
  DEPS handpick_telemetry handpick_mcap handpick_wire handpick_dds handpick_app
       handpick_config handpick_kinematics handpick_logging CLI11::CLI11 fmt::fmt)
