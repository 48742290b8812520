# The DDS wire contract: .idl files generated to C by Cyclone's idlc, compiled once into
# the static library handpick_idl. Consumers include "handpick.h" (every type) or one of
# "handpick_operator.h" / "handpick_robot.h".
set(HANDPICK_IDL_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/handpick_common.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/handpick_operator.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/handpick_robot.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/handpick.idl)
idlc_generate(TARGET handpick_idl_generated
  FILES ${HANDPICK_IDL_FILES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)

# The generated sources are INTERFACE sources of handpick_idl_generated; compile them here
# once instead of in every consumer.
get_target_property(HANDPICK_IDL_SOURCES handpick_idl_generated INTERFACE_SOURCES)
add_library(handpick_idl STATIC ${HANDPICK_IDL_SOURCES})
add_dependencies(handpick_idl handpick_idl_generated_generate)
target_include_directories(handpick_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(handpick_idl PUBLIC CycloneDDS::ddsc)
