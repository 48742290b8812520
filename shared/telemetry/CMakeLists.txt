# Telemetry as protobuf: schemas mirroring the DDS wire contract plus Foxglove's well-known
# schemas, conversions, link transforms from FK, the channel catalog and the DDS tap that
# recorders (MCAP) and the Foxglove bridge share.
set(TELEMETRY_PROTO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(TELEMETRY_GEN_ROOT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(GLOB_RECURSE TELEMETRY_PROTOS CONFIGURE_DEPENDS ${TELEMETRY_PROTO_ROOT}/*.proto)
set(TELEMETRY_PROTO_SOURCES)
foreach(proto ${TELEMETRY_PROTOS})
  file(RELATIVE_PATH rel ${TELEMETRY_PROTO_ROOT} ${proto})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  list(APPEND TELEMETRY_PROTO_SOURCES ${TELEMETRY_GEN_ROOT}/${stem}.pb.cc)
  add_custom_command(
    OUTPUT ${TELEMETRY_GEN_ROOT}/${stem}.pb.cc ${TELEMETRY_GEN_ROOT}/${stem}.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TELEMETRY_GEN_ROOT}
    COMMAND protobuf::protoc --proto_path=${TELEMETRY_PROTO_ROOT} --cpp_out=${TELEMETRY_GEN_ROOT}
            ${rel}
    WORKING_DIRECTORY ${TELEMETRY_PROTO_ROOT}
    DEPENDS ${TELEMETRY_PROTOS} protobuf::protoc
    COMMENT "protoc ${rel}")
endforeach()
add_library(handpick_telemetry_proto STATIC ${TELEMETRY_PROTO_SOURCES})
target_link_libraries(handpick_telemetry_proto PUBLIC protobuf::libprotobuf)
target_include_directories(handpick_telemetry_proto PUBLIC ${TELEMETRY_GEN_ROOT})

handpick_library(handpick_telemetry NO_UNITY
  SOURCES
    descriptor_set.cc
    link_transforms.cc
    telemetry_convert.cc
    telemetry_channels.cc
    telemetry_tap.cc
  DEPS handpick_telemetry_proto handpick_kinematics handpick_dds
       handpick_idl handpick_wire)
