handpick_library(handpick_app SOURCES program.cc DEPS handpick_config handpick_logging CLI11::CLI11)
target_compile_definitions(handpick_app PRIVATE HANDPICK_VERSION="${PROJECT_VERSION}")
