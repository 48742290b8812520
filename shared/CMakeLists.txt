# Pure libraries: no process of their own and no device I/O. config, logging and app come first
# because the others use their helpers at configure time.
add_subdirectory(config)
add_subdirectory(logging)
add_subdirectory(app)
file(GLOB shared_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${shared_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "/(config|logging|app)$")
    add_subdirectory(${dir})
  endif()
endforeach()
