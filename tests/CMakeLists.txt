# Tests by kind (CTest labels): unit, integration, fault, security, fuzz, browser, bench.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
file(GLOB TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
