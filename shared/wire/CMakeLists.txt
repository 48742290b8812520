# The wire contract's helpers both sides share: the names of its enum values.
handpick_library(handpick_wire
  SOURCES wire_enum_names.cc
  DEPS handpick_idl)
