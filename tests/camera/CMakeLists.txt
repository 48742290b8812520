# The camera process (robot_server/camera): the frame stamp, the GStreamer pipeline, the
# status, and the whole program over DDS.
handpick_test(frame_stamp_test LABEL unit SANITIZE SOURCES frame_stamp_test.cc DEPS handpick_frame_stamp)
handpick_test(camera_pipeline_test LABEL integration TIMEOUT 60
  SOURCES camera_pipeline_test.cc DEPS handpick_camera_pipeline)
