# The station's session logic alone (no DDS, no terminal), and the hand-source hooks it drives.
handpick_test(station_core_test LABEL unit SANITIZE
  SOURCES station_core_test.cc
  DEPS handpick_station_core handpick_hand_sources)

# A robot sending impossible samples (NaN, ±inf, huge, unknown enums, malformed text, another
# wire version, another robot's) at a real station, console and dashboard.
handpick_test(hostile_robot_samples_test LABEL security TIMEOUT 180
  SOURCES hostile_robot_samples_test.cc
  DEPS handpick_system_test_support handpick_web_test_client)
add_dependencies(hostile_robot_samples_test operator_station handpick-monitor)
