#include "shared/app/program.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "shared/config/config_loader.h"
#include "shared/logging/logging.h"

namespace handpick::app {

void AddCommonFlags(CLI::App& app, CommonFlags& flags) {
  app.add_option("--config", flags.config_file,
                 "Configuration file in protobuf text format, merged over the built-in defaults")
      ->check(CLI::ExistingFile);
  app.add_flag("--print-config", flags.print_config,
               "Print the effective configuration (defaults included) and exit");
  app.add_option("--log-level", flags.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  app.set_version_flag("--version", std::string(app.get_name()) + " " + Version());
}

int RunProgram(CLI::App& app, int argc, char** argv, CommonFlags& flags,
               const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  const std::string name = app.get_name();
  try {
    logging::SetLevel(flags.log_level);
    return body();
  } catch (const config::ConfigError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return kExitFailure;
  }
}

int PrintConfig(const google::protobuf::Message& config) {
  std::cout << config::ToText(config);
  return kExitOk;
}

const char* Version() { return HANDPICK_VERSION; }

}  // namespace handpick::app
