# The station's session logic alone (no DDS, no terminal), and the hand-source hooks it drives.
handpick_test(station_core_test LABEL unit SANITIZE
  SOURCES station_core_test.cc
  DEPS handpick_station_core handpick_hand_sources)
