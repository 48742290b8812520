# Robot-side programs: the server, hardware backends, setup tools.
foreach(dir hardware core tools server camera)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
