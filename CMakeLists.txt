cmake_minimum_required(VERSION 3.25)
project(handpick VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Hand-guided fruit harvesting robot")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HANDPICK_BUILD_TESTS "Build the tests and benchmarks" ON)
option(HANDPICK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/deploy/cmake)
include(HandpickHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(CycloneDDS REQUIRED)

add_subdirectory(idl)
add_subdirectory(shared)
add_subdirectory(operator_station)
add_subdirectory(robot_server)
if(HANDPICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(deploy/packaging/Packaging.cmake)  # Debian packages: cpack -G DEB
