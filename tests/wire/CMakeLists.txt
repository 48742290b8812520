# Tests of shared/wire: the wire contract's enum names.
handpick_test(wire_unit_test LABEL unit
  SOURCES wire_enum_names_test.cc
  DEPS handpick_wire)
