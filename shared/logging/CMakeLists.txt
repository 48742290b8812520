handpick_library(handpick_logging SOURCES logging.cc DEPS spdlog::spdlog fmt::fmt)
