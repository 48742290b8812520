# The camera process (robot_server/camera): the frame stamp, the GStreamer pipeline, the
# status, and the whole program over DDS.
handpick_test(frame_stamp_test LABEL unit SANITIZE SOURCES frame_stamp_test.cc DEPS handpick_frame_stamp)
handpick_test(camera_health_test LABEL unit SANITIZE SOURCES camera_health_test.cc DEPS handpick_camera_node)
handpick_test(loss_based_bitrate_test LABEL unit SANITIZE
  SOURCES loss_based_bitrate_test.cc DEPS handpick_loss_based_bitrate)
handpick_test(camera_pipeline_test LABEL integration TIMEOUT 60
  SOURCES camera_pipeline_test.cc DEPS handpick_camera_pipeline)
handpick_test(camera_process_test LABEL integration TIMEOUT 120
  SOURCES camera_process_test.cc
  DEPS handpick_dds_test_support handpick_test_process_run)
handpick_built_program_paths(camera_process_test PRIVATE HANDPICK_CAMERA_PROGRAM handpick-camera)
add_dependencies(camera_process_test handpick-camera)
# The camera in an MCAP recording, decoded by ffprobe/ffmpeg and its stamps read back; replayed.
handpick_test(camera_recording_test LABEL integration TIMEOUT 120
  SOURCES camera_recording_test.cc
  DEPS handpick_dds_test_support handpick_test_process_run handpick_mcap handpick_telemetry
       handpick_frame_stamp nlohmann_json::nlohmann_json)
handpick_built_program_paths(camera_recording_test PRIVATE
  HANDPICK_CAMERA_PROGRAM handpick-camera HANDPICK_MONITOR_PROGRAM handpick-monitor)
add_dependencies(camera_recording_test handpick-camera handpick-monitor)
# The video channel live in Foxglove's official client (node, @foxglove/ws-protocol).
find_program(HANDPICK_NODE node)  # the same cache entry as tests/operator_station/monitor/foxglove's
if(NOT HANDPICK_NODE)
  set(HANDPICK_NODE "")
endif()
handpick_test(camera_foxglove_test LABEL browser TIMEOUT 180
  SOURCES camera_foxglove_test.cc
  DEPS handpick_dds_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(camera_foxglove_test PRIVATE HANDPICK_NODE_PROGRAM="${HANDPICK_NODE}")
handpick_built_program_paths(camera_foxglove_test PRIVATE
  HANDPICK_CAMERA_PROGRAM handpick-camera HANDPICK_MONITOR_PROGRAM handpick-monitor)
add_dependencies(camera_foxglove_test handpick-camera handpick-monitor)

# The camera's WebRTC video: the viewers' branches and signalling (unit), and the whole path in
# headless Chromium (browser): handpick-camera --test-source + operator_station +
# handpick-monitor dashboard over real DDS, tests/js/camera_view.mjs reading the frames' stamps
# back.
handpick_test(camera_signal_unit_test LABEL unit
  SOURCES video_message_test.cc webrtc_viewers_test.cc
  DEPS handpick_console handpick_webrtc_viewers handpick_dds_test_support)

handpick_library(handpick_camera_test_rig
  SOURCES camera_rig.cc
  DEPS handpick_process_test_support)
handpick_built_program_paths(handpick_camera_test_rig PRIVATE
  HANDPICK_CAMERA_PROGRAM handpick-camera)

handpick_test(camera_view_test LABEL browser TIMEOUT 300
  SOURCES camera_view_test.cc
  DEPS handpick_camera_test_rig)
add_dependencies(camera_view_test handpick-camera operator_station handpick-monitor)

# The video across the two-host link of tests/network (namespaces, loss, delay, a cut).
handpick_library(handpick_two_host_video
  SOURCES two_host_video.cc
  DEPS handpick_camera_test_rig handpick_network_test_support)

# The video through Debian's coturn on the operator's host, the page allowed relayed
# candidates only.
handpick_test(camera_turn_test LABEL fault TIMEOUT 240
  SOURCES camera_turn_test.cc
  DEPS handpick_two_host_video)
add_dependencies(camera_turn_test handpick-camera handpick-monitor)

handpick_test(camera_link_test LABEL fault COST 40 TIMEOUT 400
  SOURCES camera_link_test.cc
  DEPS handpick_two_host_video)
add_dependencies(camera_link_test handpick-camera handpick-monitor handpick-netem-delay)

handpick_benchmark(camera_glass_to_glass_bench
  SOURCES camera_glass_to_glass_bench.cc
  DEPS handpick_two_host_video CLI11::CLI11
  SMOKE_ARGS --seconds 5)
target_compile_definitions(camera_glass_to_glass_bench PRIVATE
  HANDPICK_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
if(TARGET camera_glass_to_glass_bench)
  add_dependencies(camera_glass_to_glass_bench handpick-camera handpick-monitor
    handpick-netem-delay)
endif()
