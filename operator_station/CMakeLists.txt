# Operator-side programs: the station, its hand sources, the browser console, the offline hand
# tools, and the monitoring tools (monitor/: with its recording and Foxglove bridge). Every
# sub-folder with a CMakeLists.txt is built.
file(GLOB station_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${station_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
