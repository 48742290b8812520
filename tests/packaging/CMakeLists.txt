# Packaging checks: the command-line conventions of every installed program and the files the
# Debian packages install. The packages themselves are built and installed by
# deploy/ci/package.sh.
get_property(handpick_programs GLOBAL PROPERTY HANDPICK_PROGRAMS)
set(program_rows "")
foreach(program ${handpick_programs})
  string(APPEND program_rows "    {\"${program}\", \"$<PATH:RELATIVE_PATH,$<TARGET_FILE:${program}>,${PROJECT_BINARY_DIR}>\"},\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/installed_programs.inc CONTENT "${program_rows}")

handpick_test(packaging_conventions_test LABEL integration TIMEOUT 120
  SOURCES program_conventions_test.cc DEPS handpick_test_process_run handpick_test_built_program)
target_include_directories(packaging_conventions_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(packaging_conventions_test PRIVATE
  HANDPICK_VERSION="${PROJECT_VERSION}")
add_dependencies(packaging_conventions_test ${handpick_programs})

handpick_test(packaging_site_files_test LABEL unit SOURCES site_files_test.cc DEPS handpick_app handpick_config)

# The user documentation against the tree (issue 18): links, named build/ programs and shown
# outputs (docs_pages.h). The programs it runs come from the build under test.
add_library(handpick_docs_pages STATIC docs_pages.cc)
target_include_directories(handpick_docs_pages PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(handpick_docs_pages PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick_docs_pages PUBLIC handpick_test_process_run
                      handpick_test_built_program PRIVATE nlohmann_json::nlohmann_json)

# Every executable target of the build, relative to the build root: the docs may name only
# these. Written once every directory has added its targets (a deferred call at the top level).
function(handpick_write_build_executables output)
  set(rows "")
  set(dirs ${PROJECT_SOURCE_DIR})
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target ${targets})
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        string(APPEND rows
               "    \"$<PATH:RELATIVE_PATH,$<TARGET_FILE:${target}>,${PROJECT_BINARY_DIR}>\",\n")
      endif()
    endforeach()
  endwhile()
  file(GENERATE OUTPUT ${output} CONTENT "${rows}")
endfunction()
cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL
  handpick_write_build_executables [[${CMAKE_CURRENT_BINARY_DIR}/build_executables.inc]])")

handpick_test(packaging_docs_check_test LABEL unit TIMEOUT 120 SOURCES docs_check_test.cc
  DEPS handpick_docs_pages)
target_include_directories(packaging_docs_check_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(packaging_docs_check_test ${handpick_programs})

handpick_test(packaging_docs_session_output_test LABEL integration TIMEOUT 180
  SOURCES docs_session_output_test.cc DEPS handpick_docs_pages handpick_dds_test_support)
add_dependencies(packaging_docs_session_output_test robot_server operator_station
  handpick-monitor)
