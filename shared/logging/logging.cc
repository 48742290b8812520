#include "shared/logging/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace handpick::logging {
namespace {

std::mutex& Mutex() {
  static std::mutex mutex;
  return mutex;
}

spdlog::level::level_enum& CurrentLevel() {
  static spdlog::level::level_enum level = spdlog::level::info;
  return level;
}

spdlog::sink_ptr& SharedSink() {
  static spdlog::sink_ptr sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  return sink;
}

}  // namespace

void SetLevel(std::string_view name) {
  const std::string text(name);
  const auto level = spdlog::level::from_str(text);
  if (level == spdlog::level::off && text != "off") {
    throw std::invalid_argument("unknown log level '" + text +
                                "'; use trace, debug, info, warn, error, critical or off");
  }
  std::lock_guard lock(Mutex());
  CurrentLevel() = level;
  spdlog::apply_all([level](const std::shared_ptr<spdlog::logger>& logger) {
    logger->set_level(level);
  });
}

std::shared_ptr<spdlog::logger> Get(std::string_view component) {
  const std::string name(component);
  std::lock_guard lock(Mutex());
  if (auto existing = spdlog::get(name)) return existing;
  auto logger = std::make_shared<spdlog::logger>(name, SharedSink());
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%-5l%$ [%n] %v");
  logger->set_level(CurrentLevel());
  spdlog::register_logger(logger);
  return logger;
}

}  // namespace handpick::logging
