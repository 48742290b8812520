# Tests of shared/wire: the topic catalog, the enum names, samples as JSON and their checks
# (also under ASan+UBSan: they read hostile samples field by field).
handpick_test(wire_unit_test LABEL unit SANITIZE
  SOURCES
    sample_check_test.cc
    sample_json_test.cc
    topic_catalog_test.cc
    wire_enum_names_test.cc
  DEPS handpick_wire)

# The protobuf mirrors: every field of every topic both ways, through Cyclone's type description.
handpick_test(proto_mirror_test LABEL unit
  SOURCES proto_mirror_test.cc
  DEPS handpick_proto_mirror handpick_hardening_support)
