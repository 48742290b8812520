# Configuration schemas (protobuf, proto2 for explicit presence and defaults) and loading.
set(PROTO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(GEN_ROOT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(GLOB CONFIG_PROTOS CONFIGURE_DEPENDS ${PROTO_ROOT}/handpick/config/*.proto)
set(CONFIG_PROTO_SOURCES)
foreach(proto ${CONFIG_PROTOS})
  file(RELATIVE_PATH rel ${PROTO_ROOT} ${proto})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  list(APPEND CONFIG_PROTO_SOURCES ${GEN_ROOT}/${stem}.pb.cc)
  add_custom_command(
    OUTPUT ${GEN_ROOT}/${stem}.pb.cc ${GEN_ROOT}/${stem}.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_ROOT}
    COMMAND protobuf::protoc --proto_path=${PROTO_ROOT} --cpp_out=${GEN_ROOT} ${rel}
    WORKING_DIRECTORY ${PROTO_ROOT}
    DEPENDS ${CONFIG_PROTOS} protobuf::protoc
    COMMENT "protoc ${rel}")
endforeach()
add_library(handpick_config_proto STATIC ${CONFIG_PROTO_SOURCES})
target_link_libraries(handpick_config_proto PUBLIC protobuf::libprotobuf)
target_include_directories(handpick_config_proto PUBLIC ${GEN_ROOT})
# Where the .proto files are, for tools that need the schemas at run time (MCAP, Foxglove).
set(HANDPICK_CONFIG_PROTO_ROOT ${PROTO_ROOT} CACHE INTERNAL "")

handpick_embed_text(ROBOT_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/robot.default.pbtxt kRobotDefaultsText)
handpick_embed_text(OPERATOR_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/operator.default.pbtxt kOperatorDefaultsText)
handpick_embed_text(CAMERA_DEFAULTS ${PROJECT_SOURCE_DIR}/deploy/config/camera.default.pbtxt kCameraDefaultsText)

handpick_library(handpick_config
  SOURCES config_loader.cc ${ROBOT_DEFAULTS} ${OPERATOR_DEFAULTS} ${CAMERA_DEFAULTS}
  DEPS handpick_config_proto)
