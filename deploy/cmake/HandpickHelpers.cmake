# Build conventions shared by every target of handpick.

set(HANDPICK_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict overlaps inside std::string concatenation at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND HANDPICK_WARNINGS -Wno-restrict)
endif()
if(HANDPICK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# handpick_library(NAME SOURCES ... [DEPS ...]): a static library of the project with its
# include root at the repository top, so headers are included as "shared/kinematics/x.h".
function(handpick_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# handpick_program(NAME SOURCES ... [DEPS ...]): an installed executable.
function(handpick_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# handpick_test(NAME LABEL kind SOURCES ... [DEPS ...] [TIMEOUT s] [RUN_SERIAL]):
# a GoogleTest binary registered as one CTest test with the given label
# (unit, integration, fault, security, fuzz, browser, bench).
function(handpick_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    message(FATAL_ERROR "handpick_test(${name}): LABEL is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "HANDPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};HANDPICK_BINARY_DIR=${PROJECT_BINARY_DIR}")
  if(ARG_RUN_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

# handpick_benchmark(NAME SOURCES ... [DEPS ...] [SMOKE_ARGS ...]): a benchmark program.
# It is registered as a CTest test labelled `bench` that runs it briefly with SMOKE_ARGS,
# so benchmarks keep building and running; `ctest -LE bench` (the default suite) skips it.
function(handpick_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;SMOKE_ARGS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  add_test(NAME ${name} COMMAND ${name} ${ARG_SMOKE_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT 900
    ENVIRONMENT "HANDPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};HANDPICK_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

# handpick_embed_text(OUT_VAR FILE SYMBOL): generates a .cc defining
# `extern const char SYMBOL[]` with the file's contents, for built-in default configs.
function(handpick_embed_text out_var file symbol)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${symbol}.cc)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/deploy/cmake/EmbedText.cmake
    DEPENDS ${file} ${PROJECT_SOURCE_DIR}/deploy/cmake/EmbedText.cmake
    COMMENT "Embedding ${file}")
  set(${out_var} ${out} PARENT_SCOPE)
endfunction()
