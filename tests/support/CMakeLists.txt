# Test support shared by several suites.
add_library(handpick_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(handpick_test_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_allocation_counter PRIVATE ${HANDPICK_WARNINGS})

# Runs a command-line program to completion with stdout and stderr captured apart.
add_library(handpick_test_process_run STATIC process_run.cc)
target_include_directories(handpick_test_process_run PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(handpick_test_process_run PRIVATE ${HANDPICK_WARNINGS})
