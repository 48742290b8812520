# handpick-kinematics: forward and inverse kinematics of the configured arm from the shell,
# for installers and scripts (exit code 3 when a target is unreachable).
handpick_program(handpick-kinematics
  SOURCES kinematics_main.cc kinematics_report.cc
  DEPS handpick_app handpick_kinematics handpick_config nlohmann_json::nlohmann_json fmt::fmt)
