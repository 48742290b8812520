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
