# Hostile numbers in every numeric field of every sample the robot takes in: the intake checks
# alone (unit) and a real robot_server over real DDS (integration).
handpick_library(handpick_hardening_support
  SOURCES wire_numeric_fields.cc hostile_operator.cc
  DEPS handpick_idl handpick_dds)

handpick_test(target_field_bounds_test LABEL unit SANITIZE
  SOURCES target_field_bounds_test.cc
  DEPS handpick_hardening_support handpick_robot_node handpick_config)

handpick_test(incoming_fields_dds_test LABEL integration SANITIZE COST 17 TIMEOUT 300
  SOURCES incoming_fields_dds_test.cc
  DEPS handpick_hardening_support handpick_system_test_support)
add_dependencies(incoming_fields_dds_test robot_server)
