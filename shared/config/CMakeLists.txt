# Configuration schemas (protobuf, proto2 for explicit presence and defaults) and loading.
handpick_proto_library(handpick_config_proto ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)

handpick_embed_text(ROBOT_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/robot.default.pbtxt kRobotDefaultsText)
handpick_embed_text(OPERATOR_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/operator.default.pbtxt kOperatorDefaultsText)
handpick_embed_text(CAMERA_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/camera.default.pbtxt kCameraDefaultsText)

handpick_library(handpick_config
  SOURCES config_loader.cc ${ROBOT_DEFAULTS} ${OPERATOR_DEFAULTS} ${CAMERA_DEFAULTS}
  DEPS handpick_config_proto)
