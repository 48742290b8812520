# handpick-monitor: the read-only DDS monitor (status, echo, stats, log, report, record, replay,
# foxglove, dashboard). It depends on the wire contract (shared/), never on the station; its
# MCAP recording and Foxglove bridge live beneath it.
# handpick_monitor_core holds the pure parts other tools reuse (status lines, latency and pick
# statistics; samples as JSON and topic names are in shared/wire); handpick_monitor the DDS
# commands.
handpick_library(handpick_monitor_core
  SOURCES
    human_text.cc
    rate_meter.cc
    stats_collector.cc
    stats_report.cc
    status_board.cc
    target_latency_tracker.cc
  DEPS handpick_idl handpick_wire handpick_dds handpick_stats nlohmann_json::nlohmann_json fmt::fmt)

add_subdirectory(recording)
add_subdirectory(foxglove)

# The read-only dashboard: the console's page and state model, served without controls.
handpick_library(handpick_dashboard
  SOURCES dashboard/dashboard_command.cc
  DEPS handpick_console handpick_web handpick_app CLI11::CLI11)

handpick_library(handpick_monitor
  SOURCES
    believed_samples.cc
    echo_command.cc
    harvest_log_command.cc
    monitor_cli.cc
    monitor_qos.cc
    report/harvest_report_command.cc
    stats_command.cc
    status_command.cc
    stop_signal.cc
  DEPS handpick_monitor_core handpick_dds handpick_app handpick_config handpick_logging
       CLI11::CLI11 handpick_foxglove handpick_recording handpick_dashboard handpick_harvest_log
       handpick_harvest_report)

# The harvest report: figures from a harvest log, drawn as an offline HTML page, JSON or CSV.
handpick_library(handpick_harvest_report
  SOURCES
    report/harvest_figures_export.cc
    report/harvest_report_page.cc
    report/local_time.cc
    report/svg_plot.cc
  DEPS handpick_harvest_figures handpick_harvest_log handpick_stats handpick_web
       nlohmann_json::nlohmann_json fmt::fmt)

handpick_program(handpick-monitor SOURCES main.cc DEPS handpick_monitor)
