# The wire contract's helpers both sides share, above idl/*.idl.
# handpick_wire_topics: the one topic table (wire_topics.h), header-only and include-free, so
# that handpick_dds can expand its topic traits from it without depending on anything above.
add_library(handpick_wire_topics INTERFACE)
target_include_directories(handpick_wire_topics INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(handpick_wire_topics INTERFACE handpick_idl)

# handpick_wire: the topic catalog and type dispatch, the enum names, samples as JSON and the
# plausibility check of received samples, and the camera's signalling samples.
handpick_library(handpick_wire
  SOURCES
    camera_signal.cc
    sample_check.cc
    sample_json.cc
    topic_catalog.cc
    wire_enum_names.cc
  DEPS handpick_wire_topics handpick_idl handpick_dds nlohmann_json::nlohmann_json)

# The protobuf mirrors of the wire types (proto/handpick/telemetry, for recordings and viewers)
# and the conversions both ways, one per row of the topic table.
handpick_proto_library(handpick_wire_proto ROOT ${CMAKE_CURRENT_SOURCE_DIR}/proto)
handpick_library(handpick_proto_mirror NO_UNITY
  SOURCES proto_mirror.cc
  DEPS handpick_wire_proto handpick_wire_topics handpick_idl handpick_dds)
