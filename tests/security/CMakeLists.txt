# DDS Security tests: identities made by deploy/security/make-identities.sh at test time,
# robot_server and the operators as real processes over real Cyclone DDS with its security
# plugins on loopback, and a tcpdump capture of the wire.
handpick_library(handpick_security_test_support
  SOURCES security_test_env.cc secure_robot_watch.cc
  DEPS handpick_system_test_support)
handpick_built_program_paths(handpick_security_test_support PRIVATE
  HANDPICK_SECURITY_INTRUDER_PROGRAM security_intruder)

handpick_light_command_line_files(security_intruder.cc)
add_executable(security_intruder security_intruder.cc)
target_include_directories(security_intruder PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(security_intruder PRIVATE ${HANDPICK_WARNINGS})
target_link_libraries(security_intruder PRIVATE handpick_system_test_support CLI11::CLI11)

# Files, flags, diagnosis and the identity script: no robot, a few participants in-process.
handpick_test(security_setup_test LABEL security TIMEOUT 120
  SOURCES security_setup_test.cc
  DEPS handpick_security_test_support)

# Whole programs: authorized operation with encryption, intruders, the monitor's limits.
handpick_test(security_system_test LABEL security COST 22 TIMEOUT 400
  SOURCES security_system_test.cc
  DEPS handpick_security_test_support)
add_dependencies(security_system_test security_intruder robot_server system_target_injector)

# Secure vs plain participant creation time (label bench; the smoke run makes three of each).
handpick_benchmark(security_participant_bench
  SOURCES security_participant_bench.cc
  DEPS handpick_security_test_support CLI11::CLI11
  SMOKE_ARGS --rounds 3)
