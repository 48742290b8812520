# The camera's WebRTC video: the viewers' branches and signalling (unit), and the whole path in
# headless Chromium (browser): handpick-camera-webrtc + operator_station + handpick-monitor
# dashboard over real DDS, tests/js/camera_view.mjs reading the frames' stamps back.
handpick_test(camera_signal_unit_test LABEL unit
  SOURCES video_message_test.cc webrtc_viewers_test.cc
  DEPS handpick_console handpick_webrtc_viewers handpick_dds_test_support)

handpick_library(handpick_camera_test_rig
  SOURCES camera_rig.cc
  DEPS handpick_system_test_support)
handpick_built_program_paths(handpick_camera_test_rig PRIVATE
  HANDPICK_CAMERA_WEBRTC_PROGRAM handpick-camera-webrtc)

handpick_test(camera_view_test LABEL browser TIMEOUT 300
  SOURCES camera_view_test.cc
  DEPS handpick_camera_test_rig)
add_dependencies(camera_view_test handpick-camera-webrtc operator_station handpick-monitor)

handpick_benchmark(camera_glass_to_glass_bench
  SOURCES camera_glass_to_glass_bench.cc
  DEPS handpick_camera_test_rig CLI11::CLI11
  SMOKE_ARGS --seconds 5)
target_compile_definitions(camera_glass_to_glass_bench PRIVATE
  HANDPICK_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
if(TARGET camera_glass_to_glass_bench)
  add_dependencies(camera_glass_to_glass_bench handpick-camera-webrtc handpick-monitor)
endif()
