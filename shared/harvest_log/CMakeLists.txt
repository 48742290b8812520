# The harvest log: picks, sessions and faults in SQLite (robot state folder or a monitor's
# --db), built from the robot's published samples and written off the control loop.
find_package(SQLite3 REQUIRED)
handpick_library(handpick_harvest_log
  SOURCES harvest_log_builder.cc harvest_log_db.cc harvest_log_writer.cc
  DEPS handpick_idl handpick_wire handpick_kinematics handpick_logging handpick_thread_priority SQLite::SQLite3 nlohmann_json::nlohmann_json)

# The day's figures from the log's rows (picks per hour, time per fruit, phases, faults): pure,
# shared by the monitor's report and the console's session tiles.
handpick_library(handpick_harvest_figures SOURCES harvest_figures.cc DEPS handpick_stats)
