# Tests by kind (CTest labels): unit, integration, fault, security, fuzz, browser, bench.
# The folders mirror the source tree (tests/robot_server/core tests robot_server/core); the
# cross-cutting kinds (system, faults, network, security, soak, fuzz, hardening, packaging) stand
# at the top, beside support/ (the helpers every kind shares).
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
add_subdirectory(support)

# Adds every folder under `parent` that has a CMakeLists.txt; a folder without one (a
# component such as robot_server/) is searched the same way. A folder's own CMakeLists.txt adds
# its subfolders (hardware/ adds dynamixel/).
function(handpick_add_test_folders parent)
  file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${parent}/*)
  foreach(dir ${children})
    if(NOT IS_DIRECTORY ${dir} OR dir MATCHES "/(support|js|node_modules)$")
      continue()
    elseif(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    else()
      handpick_add_test_folders(${dir})
    endif()
  endforeach()
endfunction()
handpick_add_test_folders(${CMAKE_CURRENT_SOURCE_DIR})
