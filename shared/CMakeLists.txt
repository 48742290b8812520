# Pure libraries: no process of their own and no device I/O.
add_subdirectory(config)
add_subdirectory(logging)
add_subdirectory(app)
foreach(dir kinematics hand dds stats)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
