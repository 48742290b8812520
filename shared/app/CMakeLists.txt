handpick_library(handpick_app NO_UNITY SOURCES program.cc env_file.cc data_paths.cc state_directory.cc systemd_notify.cc
  DEPS handpick_config handpick_logging CLI11::CLI11 fmt::fmt)
target_compile_definitions(handpick_app PRIVATE HANDPICK_VERSION="${PROJECT_VERSION}"
  HANDPICK_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/handpick")
# The clone's paths, for this one file only: they make whatever they reach miss the compile
# cache in another clone.
set_source_files_properties(data_paths.cc PROPERTIES COMPILE_DEFINITIONS
  "HANDPICK_BUILD_DIR=\"${PROJECT_BINARY_DIR}\";HANDPICK_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/deploy\"")
# Apart from handpick_app so the web server and the log writers can leave the real-time class
# without linking the programs' command-line layer.
handpick_library(handpick_thread_priority SOURCES thread_priority.cc
  DEPS handpick_logging CLI11::CLI11)
