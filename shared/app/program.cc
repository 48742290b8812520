#include "shared/app/program.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "shared/app/env_file.h"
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

// Moves the options written before the subcommand that the subcommand knows and the program
// does not (e.g. `handpick-monitor --domain 5 status`) to just after it, so the subcommand
// parses them as if written there: its own defaults, environment variables and counts stay in
// force. `args` holds the arguments without the program name, in order.
void MoveSubcommandOptionsAfterSubcommand(const CLI::App& app, std::vector<std::string>& args) {
  std::vector<std::vector<std::string>> foreign;  // each: the option, then its value if any
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& token = args[i];
    if (token == "--") return;
    if (const CLI::App* sub = Subcommand(app, token)) {
      std::vector<std::string> after = {token};
      for (const auto& option : foreign) {
        auto& to = sub->get_option_no_throw(OptionName(option.front())) ? after : kept;
        to.insert(to.end(), option.begin(), option.end());
      }
      kept.insert(kept.end(), after.begin(), after.end());
      kept.insert(kept.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      args = std::move(kept);
      return;
    }
    const std::string name = OptionName(token);
    const CLI::Option* own = name.empty() ? nullptr : app.get_option_no_throw(name);
    const CLI::Option* other = name.empty() || own ? nullptr : SubcommandOption(app, name);
    if (other) foreign.push_back({});
    std::vector<std::string>& to = other ? foreign.back() : kept;
    to.push_back(token);
    const CLI::Option* option = own ? own : other;
    const bool value_follows = option && option->get_items_expected_min() > 0 &&
                               token.find('=') == std::string::npos && i + 1 < args.size();
    if (value_follows) to.push_back(args[++i]);
  }
}

// Edits (insert, delete, replace, swap two neighbours) that turn `a` into `b`.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t replace = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, replace});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The long option names (without "--") `unknown` could have meant: those of `app` and of the
// subcommands parsed (whose unknown options fall through to their parent).
void CollectLongNames(const CLI::App& app, std::vector<std::string>& names) {
  for (const CLI::Option* option : app.get_options()) {
    names.insert(names.end(), option->get_lnames().begin(), option->get_lnames().end());
  }
  for (const CLI::App* sub : app.get_subcommands()) CollectLongNames(*sub, names);
}

// The known long option nearest to `unknown` if it is a typo of it (at most a third of its
// letters edited, at least one), or "".
std::string NearestOption(const CLI::App& app, const std::string& unknown) {
  const std::string letters =
      unknown.substr(std::min(unknown.find_first_not_of('-'), unknown.size()));
  std::vector<std::string> names;
  CollectLongNames(app, names);
  std::string nearest;
  std::size_t best = std::max<std::size_t>(1, letters.size() / 3) + 1;
  for (const std::string& name : names) {
    const std::size_t distance = EditDistance(letters, name);
    if (distance < best) {
      best = distance;
      nearest = "--" + name;
    }
  }
  return nearest;
}

// "unknown option --domian; did you mean --domain?" for each left-over option; "" when no
// left-over option has a near known name (CLI11's own message then says what was not expected).
std::string UnknownOptionHints(const CLI::App& app) {
  std::string hints;
  bool any_near = false;
  for (const std::string& token : app.remaining(true)) {
    const std::string name = OptionName(token);
    if (name.empty()) continue;
    const std::string nearest = NearestOption(app, name);
    any_near = any_near || !nearest.empty();
    hints += app.get_name() + ": unknown option " + name +
             (nearest.empty() ? std::string() : "; did you mean " + nearest + "?") + "\n";
  }
  return any_near ? hints : std::string();
}

// The meaning of each exit code, as --help states it; `only` names the one program a code
// belongs to ("" = every program).
struct ExitCodeMeaning {
  ExitCode code;
  const char* meaning;
  const char* only;
};
constexpr ExitCodeMeaning kExitCodeMeanings[] = {
    {kExitOk, "success", ""},
    {kExitFailure, "the work failed at run time (device lost, peer gone, I/O error)", ""},
    {kExitUsage, "bad command line or invalid configuration (the reason is on stderr)", ""},
    {kExitUnreachable, "the target has no admissible solution", "handpick-kinematics"},
};

// "Exit codes: 0 success, 1 ..." for `program`'s --help footer.
std::string ExitCodesHelp(const std::string& program) {
  std::string text = "Exit codes:";
  for (const ExitCodeMeaning& exit : kExitCodeMeanings) {
    if (*exit.only != '\0' && program != exit.only) continue;
    text += "\n  " + std::to_string(exit.code) + "  " + exit.meaning;
  }
  return text;
}

// CLI11 (2.1) gives an environment variable to the options of every subcommand, given or
// not, and runs their callbacks: where subcommands share a variable (handpick-monitor's DDS
// flags), an unused subcommand's --domain from HANDPICK_DDS_DOMAIN overwrote the given one's
// --domain 5. A subcommand with a parse-complete callback reads the environment itself, once
// it was parsed, and only then.
void ReadTheEnvironmentOnlyInGivenSubcommands(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name().empty()) continue;  // an option group: part of its parent
    sub->parse_complete_callback([] {});
    ReadTheEnvironmentOnlyInGivenSubcommands(*sub);
  }
}

// A variable an --env-file set: its line, and the inherited environment's value it replaced.
struct FileSetting {
  EnvSetting setting;
  std::optional<std::string> inherited;
};

// Sets the variables of every --env-file in `args` in the environment, in order (a later line
// wins; the file wins over the inherited environment; the flags, parsed later, over both).
// Returns the setting in force per variable. Throws std::invalid_argument for a bad file.
std::map<std::string, FileSetting> ApplyEnvFiles(const std::vector<std::string>& args) {
  std::map<std::string, FileSetting> applied;
  for (const std::string& file : EnvFileArguments(args)) {
    for (EnvSetting& setting : ReadEnvFile(file)) {
      std::optional<std::string> inherited;
      if (const auto earlier = applied.find(setting.name); earlier != applied.end()) {
        inherited = earlier->second.inherited;
      } else if (const char* value = std::getenv(setting.name.c_str())) {
        inherited = value;
      }
      setenv(setting.name.c_str(), setting.value.c_str(), 1);
      const std::string name = setting.name;
      applied.insert_or_assign(name, FileSetting{std::move(setting), std::move(inherited)});
    }
  }
  return applied;
}

// The option names written on the command line ("--domain", "-v"), up to a "--".
std::set<std::string> OptionNamesGiven(const std::vector<std::string>& args) {
  std::set<std::string> names;
  for (const std::string& token : args) {
    if (token == "--") break;
    if (std::string name = OptionName(token); !name.empty()) names.insert(std::move(name));
  }
  return names;
}

bool GivenOnCommandLine(const CLI::Option& option, const std::set<std::string>& given) {
  for (const std::string& name : option.get_lnames()) {
    if (given.count("--" + name) > 0) return true;
  }
  for (const std::string& name : option.get_snames()) {
    if (given.count("-" + name) > 0) return true;
  }
  return false;
}

// Calls `visit` for every option of `app` and of the subcommands parsed (`all`: of every one).
template <class Visit>
void ForEachOption(const CLI::App& app, bool all, Visit&& visit) {
  for (const CLI::Option* option : app.get_options()) visit(*option);
  for (const CLI::App* sub :
       app.get_subcommands([all](const CLI::App* sub) { return all || sub->parsed(); })) {
    ForEachOption(*sub, all, visit);
  }
}

// "/etc/default/handpick-operator:9" or "the environment".
std::string OriginOf(const std::string& variable,
                     const std::map<std::string, FileSetting>& from_files) {
  const auto found = from_files.find(variable);
  if (found == from_files.end()) return "the environment";
  const FileSetting& file = found->second;
  return file.setting.origin +
         (file.inherited ? ", over the environment's " + *file.inherited : std::string());
}

// The variable a flag of `app` reads that `name` is likely a typo of, or "".
std::string NearestVariable(const CLI::App& app, const std::string& name) {
  std::string nearest;
  std::size_t best = std::max<std::size_t>(1, name.size() / 6) + 1;
  ForEachOption(app, true, [&](const CLI::Option& option) {
    const std::string variable = option.get_envname();
    if (variable.empty()) return;
    if (const std::size_t distance = EditDistance(name, variable); distance < best) {
      best = distance;
      nearest = variable;
    }
  });
  return nearest;
}

// One line per setting that came from the environment or an --env-file, after parsing: which
// flag took which variable from where, or which flag the command line gave over it; and the
// file's other variables (extra service flags, typos, ones the DDS profiles read).
void LogSettingOrigins(const CLI::App& app, const std::set<std::string>& given,
                       const std::map<std::string, FileSetting>& from_files) {
  const auto log = logging::Get("settings");
  std::set<std::string> read_by_flags;
  ForEachOption(app, false, [&](const CLI::Option& option) {
    const std::string variable = option.get_envname();
    const char* value = variable.empty() ? nullptr : std::getenv(variable.c_str());
    if (value == nullptr) return;
    read_by_flags.insert(variable);
    if (GivenOnCommandLine(option, given)) {
      std::string given_value;
      for (const std::string& result : option.results()) {
        given_value += (given_value.empty() ? "" : " ") + result;
      }
      log->info("{} {} from the command line, over {}={} ({})", option.get_name(), given_value,
                variable, value, OriginOf(variable, from_files));
    } else {
      log->info("{} {} from {} ({})", option.get_name(), value, variable,
                OriginOf(variable, from_files));
    }
  });
  for (const auto& [variable, file] : from_files) {
    if (read_by_flags.count(variable) > 0) continue;
    const std::string& where = file.setting.origin;
    if (variable.size() > 5 && variable.ends_with("_ARGS")) {
      log->info(
          "{} ({}) holds a service's extra flags: a terminal run takes them on its "
          "command line",
          variable, where);
    } else if (const std::string nearest = NearestVariable(app, variable); !nearest.empty()) {
      log->warn("{} ({}) is read by no flag of {}; did you mean {}?", variable, where,
                app.get_name(), nearest);
    } else {
      log->info("{}={} from {} (in the environment, e.g. for a DDS profile's ${{{}}})", variable,
                file.setting.value, where, variable);
    }
  }
}

// For a parse error: which values the --env-file files gave the flags the error names, so a
// bad line there is found ("--domain took HANDPICK_DDS_DOMAIN=abc from FILE:4").
std::string EnvFileHints(const CLI::App& app, const std::map<std::string, FileSetting>& from_files,
                         const std::string& error) {
  std::string hints;
  ForEachOption(app, true, [&](const CLI::Option& option) {
    const auto found = from_files.find(option.get_envname());
    if (found == from_files.end() || error.find(option.get_name()) == std::string::npos) return;
    const EnvSetting& setting = found->second.setting;
    const std::string hint = app.get_name() + ": " + option.get_name() + " took " + setting.name +
                             "=" + setting.value + " from " + setting.origin +
                             "; fix it there or give " + option.get_name() + "\n";
    if (hints.find(hint) == std::string::npos) hints += hint;
  });
  return hints;
}

}  // namespace

void AddCommonFlags(CLI::App& app, CommonFlags& flags) {
  app.add_option("--config", flags.config_file,
                 "Configuration file in protobuf text format, merged over the built-in defaults")
      ->check(CLI::ExistingFile);
  app.add_option("--env-file", flags.env_files,
                 "Environment file (VAR=value lines, e.g. /etc/default/handpick-operator) set "
                 "before the flags are read: HANDPICK_DDS_DOMAIN, HANDPICK_DDS_PROFILE, "
                 "HANDPICK_DDS_PEER, ... as the services take them; flags win; repeatable");
  app.add_flag("--print-config", flags.print_config,
               "Print the effective configuration (defaults included) and exit");
  app.add_option("--log-level", flags.log_level,
                 "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  app.set_version_flag("--version", std::string(app.get_name()) + " " + Version());
}

int RunProgram(CLI::App& app, int argc, char** argv, CommonFlags& flags,
               const std::function<int()>& body) {
  // The program's own footer is set by now (programs build their command line first).
  const std::string footer = app.get_footer();
  app.footer((footer.empty() ? std::string() : footer + "\n\n") + ExitCodesHelp(app.get_name()));
  std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  const std::string name = app.get_name();
  // Before the parse: the flags read their variables while parsing.
  std::map<std::string, FileSetting> from_files;
  try {
    from_files = ApplyEnvFiles(args);
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kExitUsage;
  }
  const std::set<std::string> given = OptionNamesGiven(args);
  ReadTheEnvironmentOnlyInGivenSubcommands(app);
  MoveSubcommandOptionsAfterSubcommand(app, args);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // A misspelt option is the likely cause of the error, even when CLI11 first trips over
    // something else (its value taken as a positional argument, a required option missing).
    const std::string hints = UnknownOptionHints(app);
    std::cerr << hints;
    if (hints.empty() || dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) {
      app.exit(e);
    } else {
      std::cerr << "Run with --help for more information.\n";
    }
    std::cerr << EnvFileHints(app, from_files, e.what());
    return kExitUsage;
  }
  try {
    logging::SetLevel(flags.log_level);
    LogSettingOrigins(app, given, from_files);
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
