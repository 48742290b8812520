# Operator-side programs: the station, its hand sources, the monitoring tools.
foreach(dir sources tools station monitor)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
