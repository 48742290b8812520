#include "shared/app/program.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "shared/config/config_loader.h"
#include "shared/logging/logging.h"

namespace handpick::app {
namespace {

// "--domain=5" -> "--domain"; a token that is not an option -> "".
std::string OptionName(const std::string& token) {
  if (token.size() < 2 || token[0] != '-') return {};
  return token.substr(0, token.find('='));
}

// The subcommand of `app` called `name`, or nullptr.
const CLI::App* Subcommand(const CLI::App& app, const std::string& name) {
  const auto named = app.get_subcommands(
      [&](const CLI::App* sub) { return !sub->get_name().empty() && sub->check_name(name); });
  return named.empty() ? nullptr : named.front();
}

// The option `name` of any subcommand of `app`, or nullptr.
const CLI::Option* SubcommandOption(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (const CLI::Option* option = sub->get_option_no_throw(name)) return option;
  }
  return nullptr;
}

// Moves the options written before the subcommand that only the subcommand knows (e.g.
// `handpick-monitor --domain 5 status`) to just after it, so the subcommand parses them as if
// written there: its own defaults, environment variables and counts stay in force. `args`
// holds the arguments without the program name, in order.
void MoveSubcommandOptionsAfterSubcommand(const CLI::App& app, std::vector<std::string>& args) {
  std::vector<std::string> moved;
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& token = args[i];
    if (token == "--") return;
    if (Subcommand(app, token) != nullptr) {
      if (moved.empty()) return;
      kept.push_back(token);
      kept.insert(kept.end(), moved.begin(), moved.end());
      kept.insert(kept.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      args = std::move(kept);
      return;
    }
    const std::string name = OptionName(token);
    const CLI::Option* own = name.empty() ? nullptr : app.get_option_no_throw(name);
    const CLI::Option* foreign = name.empty() || own ? nullptr : SubcommandOption(app, name);
    std::vector<std::string>& to = foreign ? moved : kept;
    to.push_back(token);
    const CLI::Option* option = own ? own : foreign;
    const bool value_follows = option && option->get_items_expected_min() > 0 &&
                               token.find('=') == std::string::npos && i + 1 < args.size();
    if (value_follows) to.push_back(args[++i]);
  }
}

}  // namespace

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
  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  MoveSubcommandOptionsAfterSubcommand(app, args);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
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
