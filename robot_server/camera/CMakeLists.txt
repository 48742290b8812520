# handpick-camera: the robot's camera as its own process (a media fault never stalls the arm).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET
  gstreamer-1.0>=1.22 gstreamer-app-1.0>=1.22 gstreamer-video-1.0>=1.22)

# The frame stamp alone (pure): the tests' decoder links only this.
handpick_library(handpick_frame_stamp SOURCES frame_stamp.cc)

handpick_library(handpick_camera_pipeline
  SOURCES camera_pipeline.cc
  DEPS handpick_frame_stamp handpick_config handpick_dds PkgConfig::GSTREAMER)

handpick_library(handpick_camera_node
  SOURCES camera_health.cc camera_node.cc
  DEPS handpick_camera_pipeline handpick_app handpick_logging handpick_dds)
handpick_program(handpick-camera SOURCES main.cc DEPS handpick_camera_node COMPONENT robot)
