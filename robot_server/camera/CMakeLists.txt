# handpick-camera: the robot's camera as its own process (a media fault never stalls the arm),
# with its live video to the console's and dashboard's pages over WebRTC.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET
  gstreamer-1.0>=1.22 gstreamer-app-1.0>=1.22 gstreamer-video-1.0>=1.22)
pkg_check_modules(GST_WEBRTC REQUIRED IMPORTED_TARGET
  gstreamer-1.0>=1.22 gstreamer-webrtc-1.0 gstreamer-sdp-1.0)

# The frame stamp alone (pure): the tests' decoder links only this.
handpick_library(handpick_frame_stamp SOURCES frame_stamp.cc)

handpick_library(handpick_camera_pipeline
  SOURCES camera_pipeline.cc
  DEPS handpick_frame_stamp handpick_config handpick_dds PkgConfig::GSTREAMER)

# Congestion control from the viewers' receiver reports (pure).
handpick_library(handpick_loss_based_bitrate SOURCES loss_based_bitrate.cc)

# Per-viewer webrtcbin branches on an H.264 tee (webrtc_viewers), their signalling over DDS
# (camera_signal_link).
handpick_library(handpick_webrtc_viewers
  SOURCES webrtc_viewers.cc camera_signal_link.cc
  DEPS PkgConfig::GST_WEBRTC PkgConfig::GSTREAMER handpick_dds handpick_wire handpick_idl
       handpick_logging handpick_loss_based_bitrate)

handpick_library(handpick_camera_node
  SOURCES camera_health.cc camera_node.cc
  DEPS handpick_camera_pipeline handpick_webrtc_viewers handpick_app handpick_logging handpick_dds)
handpick_program(handpick-camera SOURCES main.cc DEPS handpick_camera_node COMPONENT robot)
