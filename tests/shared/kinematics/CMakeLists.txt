# Kinematics: unit tests (Table 2 oracle, round trips, continuity, validation), the
# handpick-kinematics program test, and the closed form vs KDL LMA benchmark.
handpick_library(handpick_kinematics_testing
  SOURCES reachable_targets.cc
  DEPS handpick_kinematics)

handpick_test(kinematics_test LABEL unit SANITIZE
  SOURCES arm_model_test.cc arm_config_validation_test.cc inverse_kinematics_test.cc
          table2_oracle_test.cc ik_continuity_test.cc
  DEPS handpick_kinematics handpick_kinematics_testing handpick_config)

if(TARGET handpick-kinematics)
  handpick_test(kinematics_cli_test LABEL unit
    SOURCES kinematics_cli_test.cc
    DEPS nlohmann_json::nlohmann_json)
  add_dependencies(kinematics_cli_test handpick-kinematics)
  set_property(TEST kinematics_cli_test APPEND PROPERTY ENVIRONMENT
    "HANDPICK_KINEMATICS_PROGRAM=$<TARGET_FILE:handpick-kinematics>")
endif()

find_package(orocos_kdl REQUIRED)
handpick_benchmark(kinematics_bench
  SOURCES kinematics_bench.cc
  DEPS handpick_kinematics handpick_kinematics_testing handpick_config benchmark::benchmark
       ${orocos_kdl_LIBRARIES}
  SMOKE_ARGS --benchmark_min_time=0.01)
target_include_directories(kinematics_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
