# A precompiled header for the tests (HANDPICK_PCH, on by default): GoogleTest and GoogleMock
# take ≈ 2 s of every test file's compile time, and with the header parsed once per build a
# test file starts in ≈ 0.5 s. Only they: a precompiled header of the code's heavy headers
# (protobuf, Eigen, spdlog, CLI11) came to 260 MB with GCC, and loading it cost more than
# parsing them (measured: a 3 s file took 9 s), and CLI11's cost is code generation, which a
# precompiled header does not save.
option(HANDPICK_PCH "Precompile GoogleTest's headers once for every test" ON)

# A PCH is only valid for translation units compiled with the same macros, so the usage
# definitions of spdlog and fmt apply to every target, not only to those that link them (with
# or without the tests, so that a build of the programs alone shares its objects).
if(HANDPICK_PCH)
  add_compile_definitions(SPDLOG_SHARED_LIB SPDLOG_COMPILED_LIB SPDLOG_FMT_EXTERNAL FMT_SHARED)
endif()
if(HANDPICK_PCH AND HANDPICK_BUILD_TESTS)
  # An executable like the tests, so it is compiled as they are (-fPIE, not a library's -fPIC):
  # GCC refuses a precompiled header made with other code-generation flags.
  add_executable(handpick_test_pch ${PROJECT_SOURCE_DIR}/deploy/cmake/pch/pch_stub.cc)
  target_compile_options(handpick_test_pch PRIVATE ${HANDPICK_WARNINGS})
  target_link_libraries(handpick_test_pch PRIVATE GTest::gtest GTest::gmock)
  target_precompile_headers(handpick_test_pch PRIVATE
    <algorithm> <chrono> <cstdint> <filesystem> <functional> <map> <memory> <optional>
    <string> <thread> <vector> <gtest/gtest.h> <gmock/gmock.h>)
endif()

# handpick_use_test_pch(TARGET): TARGET's sources start from the tests' precompiled header.
function(handpick_use_test_pch target)
  if(HANDPICK_PCH AND TARGET handpick_test_pch)
    target_precompile_headers(${target} REUSE_FROM handpick_test_pch)
  endif()
endfunction()
