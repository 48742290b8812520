# The DDS wire contract: .idl files generated to C by Cyclone's idlc (deploy/cmake/IdlToC.cmake),
# compiled once into the static library handpick_idl. Consumers include "handpick.h" (every
# type) or one of "handpick_operator.h" / "handpick_robot.h".
find_program(HANDPICK_IDLC idlc REQUIRED)
set(stems handpick_common handpick_operator handpick_robot handpick_camera_signal handpick)
list(TRANSFORM stems APPEND .idl OUTPUT_VARIABLE idl_files)
list(TRANSFORM idl_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(idl_sources "")
foreach(stem ${stems})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.idl)
  set(outputs ${CMAKE_CURRENT_BINARY_DIR}/${stem}.c ${CMAKE_CURRENT_BINARY_DIR}/${stem}.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -DIDLC=${HANDPICK_IDLC} -DIDL=${idl}
            -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DEXTENSIBILITY=final
            -P ${PROJECT_SOURCE_DIR}/deploy/cmake/IdlToC.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS ${idl_files} ${PROJECT_SOURCE_DIR}/deploy/cmake/IdlToC.cmake
    COMMENT "Generating C from ${stem}.idl")
  list(APPEND idl_sources ${outputs})
endforeach()

add_library(handpick_idl STATIC ${idl_sources})
target_include_directories(handpick_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(handpick_idl PUBLIC CycloneDDS::ddsc)
