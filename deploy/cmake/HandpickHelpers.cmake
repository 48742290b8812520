# Build conventions shared by every target of handpick.

set(HANDPICK_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict overlaps inside std::string concatenation at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND HANDPICK_WARNINGS -Wno-restrict)
endif()
# Sanitizer build (deploy/ci/sanitize.sh): every target with ASan + UBSan, any UB report fatal.
if(HANDPICK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer build (clang only): coverage instrumentation everywhere, so the fuzz targets in
# tests/fuzz/ see the branches of the libraries they drive; tests/fuzz/ links -fsanitize=fuzzer.
option(HANDPICK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(HANDPICK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HANDPICK_FUZZ=ON needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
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

# Installation layout: /usr/bin, /etc/handpick, /usr/share/handpick (deploy/packaging/).
include(GNUInstallDirs)

# handpick_install_component(OUT_VAR): the install component (= Debian package, see
# deploy/packaging/) of a program defined in the current folder: robot_server/... goes to the
# robot computer's package, operator_station/... to the operator laptop's, others to none.
function(handpick_install_component out_var)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder MATCHES "^robot_server(/|$)")
    set(${out_var} robot PARENT_SCOPE)
  elseif(folder MATCHES "^operator_station(/|$)")
    set(${out_var} operator PARENT_SCOPE)
  else()
    # Not in any package (deploy/packaging/ packages robot, operator and common only).
    message(STATUS "handpick_program in ${folder}: not packaged; pass COMPONENT robot|operator "
                   "to ship it")
    set(${out_var} unpackaged PARENT_SCOPE)
  endif()
endfunction()

# handpick_program(NAME SOURCES ... [DEPS ...] [COMPONENT robot|operator|common]): an
# executable installed to bin/ in the package of its folder (handpick_install_component).
function(handpick_program name)
  cmake_parse_arguments(ARG "" "COMPONENT" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  if(NOT ARG_COMPONENT)
    handpick_install_component(ARG_COMPONENT)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${ARG_COMPONENT})
  set_property(GLOBAL APPEND PROPERTY HANDPICK_PROGRAMS ${name})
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
    ENVIRONMENT "HANDPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};HANDPICK_BINARY_DIR=${PROJECT_BINARY_DIR};STATE_DIRECTORY=${PROJECT_BINARY_DIR}/test-state/${name}")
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
    ENVIRONMENT "HANDPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};HANDPICK_BINARY_DIR=${PROJECT_BINARY_DIR};STATE_DIRECTORY=${PROJECT_BINARY_DIR}/test-state/${name}")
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
