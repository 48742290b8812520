# The camera's live video over WebRTC: per-viewer webrtcbin branches on an H.264 tee
# (webrtc_viewers), their signalling over DDS (camera_signal_link), and handpick-camera-webrtc,
# a stamped test picture served that way.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GST_WEBRTC REQUIRED IMPORTED_TARGET
  gstreamer-1.0>=1.22 gstreamer-webrtc-1.0 gstreamer-sdp-1.0 gstreamer-video-1.0)

handpick_library(handpick_webrtc_viewers
  SOURCES webrtc_viewers.cc camera_signal_link.cc
  DEPS PkgConfig::GST_WEBRTC handpick_dds handpick_wire handpick_idl handpick_logging)

handpick_program(handpick-camera-webrtc
  SOURCES webrtc_camera_main.cc
  DEPS handpick_webrtc_viewers handpick_app handpick_config handpick_dds handpick_logging)
