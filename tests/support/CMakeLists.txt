# Test support shared by several suites.
add_library(handpick_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(handpick_test_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_allocation_counter PRIVATE ${HANDPICK_WARNINGS})

# Runs a command-line program to completion with stdout and stderr captured apart.
add_library(handpick_test_process_run STATIC process_run.cc)
target_include_directories(handpick_test_process_run PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_process_run PRIVATE ${HANDPICK_WARNINGS})

# Where a program of this build is (tests/support/built_program.h).
add_library(handpick_test_built_program STATIC built_program.cc)
target_include_directories(handpick_test_built_program PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_built_program PRIVATE ${HANDPICK_WARNINGS})

# The main of every GoogleTest program (handpick_test): records each test's outcome and exits
# with ctest's skip code when a test skipped, so a skip is never counted as a pass.
add_library(handpick_test_results STATIC test_results.cc)
target_include_directories(handpick_test_results PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_results PRIVATE ${HANDPICK_WARNINGS})
add_library(handpick_test_main STATIC test_main.cc)
target_compile_options(handpick_test_main PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(handpick_test_main PUBLIC handpick_test_results GTest::gtest)

# Runs a program with its stdin on a pipe, to answer its prompts (guided commands).
add_library(handpick_test_interactive_process STATIC interactive_process.cc)
target_include_directories(handpick_test_interactive_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_interactive_process PRIVATE ${HANDPICK_WARNINGS})
