#include "tests/packaging/docs_pages.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "tests/support/built_program.h"
#include "tests/support/process_run.h"

namespace handpick::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool IsFence(const std::string& line) { return line.rfind("```", 0) == 0; }

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// The lines outside fenced code blocks, with `code spans` blanked; empty strings inside blocks,
// so indexes stay line numbers.
std::vector<std::string> ProseLines(const std::string& markdown) {
  std::vector<std::string> prose;
  bool in_block = false;
  for (const std::string& line : Lines(markdown)) {
    if (IsFence(Trim(line))) {
      in_block = !in_block;
      prose.emplace_back();
      continue;
    }
    prose.push_back(in_block ? std::string() : std::regex_replace(line, std::regex("`[^`]*`"), ""));
  }
  return prose;
}

std::string Anchor(const std::string& heading) {
  std::string anchor;
  for (const unsigned char c : heading) {
    if (std::isalnum(c) || c == '-' || c == '_' || c >= 0x80) {
      anchor += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      anchor += '-';
    }
  }
  return anchor;
}

// One shown line as a pattern: numbers not glued to a word (p99, ttyUSB0, libLeapC.so.6) match
// any number, runs of spaces any spacing, "…" anything; the rest is literal. A log line may be
// shown without its start (the time stamp and level).
std::regex LinePattern(const std::string& shown) {
  static const std::regex number(R"(^[-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)");
  const std::string ellipsis = "\xE2\x80\xA6";
  std::string pattern;
  for (std::size_t i = 0; i < shown.size();) {
    const char c = shown[i];
    const bool word_before = i > 0 && (std::isalnum(static_cast<unsigned char>(shown[i - 1])) ||
                                       shown[i - 1] == '_' || shown[i - 1] == '.');
    std::smatch match;
    const std::string rest = shown.substr(i);
    if (!word_before && std::regex_search(rest, match, number)) {
      pattern += R"([-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?)";
      i += match.length(0);
    } else if (c == ' ') {
      pattern += R"(\s+)";
      while (i < shown.size() && shown[i] == ' ') ++i;
    } else if (rest.rfind(ellipsis, 0) == 0) {
      pattern += ".*";
      i += ellipsis.size();
    } else {
      if (std::string(R"(\^$.|?*+()[]{}-)").find(c) != std::string::npos) pattern += '\\';
      pattern += c;
      ++i;
    }
  }
  return std::regex(R"((.*\s)?)" + pattern);
}

void CollectKeys(const nlohmann::json& value, const std::string& prefix,
                 std::set<std::string>* keys) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) {
      keys->insert(prefix + key);
      CollectKeys(child, prefix + key + ".", keys);
    }
  } else if (value.is_array() && !value.empty()) {
    CollectKeys(value.front(), prefix + "[].", keys);
  }
}

std::set<std::string> JsonKeys(const std::string& line) {
  std::set<std::string> keys;
  CollectKeys(nlohmann::json::parse(line), "", &keys);
  return keys;
}

std::string Joined(const std::set<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

bool IsJsonObject(const std::string& line) {
  return !line.empty() && line.front() == '{' && nlohmann::json::accept(line);
}

// The first printed line at or after `from` that has the shape of `shown`, or npos. For a JSON
// line, the first JSON line, with `*problem` saying how its keys differ.
std::size_t FindShape(const std::string& shown, const std::vector<std::string>& printed,
                      std::size_t from, std::string* problem) {
  if (IsJsonObject(shown)) {
    for (std::size_t i = from; i < printed.size(); ++i) {
      if (!IsJsonObject(printed[i])) continue;
      const std::set<std::string> want = JsonKeys(shown), got = JsonKeys(printed[i]);
      std::set<std::string> missing, extra;
      std::set_difference(want.begin(), want.end(), got.begin(), got.end(),
                          std::inserter(missing, missing.end()));
      std::set_difference(got.begin(), got.end(), want.begin(), want.end(),
                          std::inserter(extra, extra.end()));
      if (!missing.empty() || !extra.empty()) {
        *problem = "JSON keys shown but not printed: [" + Joined(missing) +
                   "]; printed but not shown: [" + Joined(extra) + "]";
      }
      return i;
    }
    return std::string::npos;
  }
  const bool exit_code = std::regex_match(shown, std::regex("[0-9]+"));
  const std::regex pattern = LinePattern(shown);
  for (std::size_t i = from; i < printed.size(); ++i) {
    const std::string line = Trim(printed[i]);
    if (exit_code ? line == shown : std::regex_match(line, pattern)) return i;
  }
  return std::string::npos;
}

}  // namespace

fs::path SourceDir() {
  const char* dir = std::getenv("HANDPICK_SOURCE_DIR");
  return dir == nullptr ? fs::path(".") : fs::path(dir);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<DocPage> ReadDocPages(const fs::path& source_dir) {
  std::vector<fs::path> paths{source_dir / "README.md"};
  for (const auto& entry : fs::directory_iterator(source_dir / "docs")) {
    if (entry.path().extension() == ".md") paths.push_back(entry.path());
  }
  std::sort(paths.begin() + 1, paths.end());
  std::vector<DocPage> pages;
  for (const fs::path& path : paths) pages.push_back({fs::absolute(path), ReadText(path)});
  return pages;
}

std::vector<DocLink> RelativeLinks(const std::string& markdown) {
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  static const std::regex url("^[a-zA-Z][a-zA-Z0-9+.-]*:");
  std::vector<DocLink> links;
  const std::vector<std::string> prose = ProseLines(markdown);
  for (std::size_t i = 0; i < prose.size(); ++i) {
    for (std::sregex_iterator it(prose[i].begin(), prose[i].end(), link), end; it != end; ++it) {
      const std::string target = (*it)[1].str();
      if (!std::regex_search(target, url)) links.push_back({static_cast<int>(i + 1), target});
    }
  }
  return links;
}

std::set<std::string> HeadingAnchors(const std::string& markdown) {
  std::set<std::string> anchors;
  std::map<std::string, int> seen;
  bool in_block = false;
  for (const std::string& line : Lines(markdown)) {
    if (IsFence(Trim(line))) in_block = !in_block;
    if (in_block || line.empty() || line.front() != '#') continue;
    const std::string heading = Trim(line.substr(line.find_first_not_of('#')));
    const std::string anchor = Anchor(heading);
    const int repeat = seen[anchor]++;
    anchors.insert(repeat == 0 ? anchor : anchor + "-" + std::to_string(repeat));
  }
  return anchors;
}

std::set<std::string> NamedBuildPrograms(const std::string& markdown) {
  static const std::regex path(R"((^|[^A-Za-z0-9_./-])build/([A-Za-z0-9_./*-]+))");
  std::set<std::string> programs;
  for (std::sregex_iterator it(markdown.begin(), markdown.end(), path), end; it != end; ++it) {
    std::string named = (*it)[2].str();
    while (!named.empty() && named.back() == '.') named.pop_back();  // a sentence's full stop
    const std::string last = named.substr(named.find_last_of('/') + 1);
    const bool looks_like_program = named.find('/') != std::string::npos && !last.empty() &&
                                    last.find_first_of(".*") == std::string::npos;
    if (looks_like_program) programs.insert(named);
  }
  return programs;
}

std::vector<ShownOutput> ShownOutputs(const std::string& markdown) {
  static const std::regex marker(R"(^<!-- output-of: (.*?) -->\s*$)");
  static const std::regex session(R"(^session( in (\S+))?$)");
  const std::vector<std::string> lines = Lines(markdown);
  std::vector<ShownOutput> outputs;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch match;
    if (!std::regex_match(lines[i], match, marker)) continue;
    const std::string command = match[1].str();
    ShownOutput base{static_cast<int>(i + 1), command, "", {}, ""};
    std::size_t fence = i + 1;
    while (fence < lines.size() && Trim(lines[fence]).empty()) ++fence;
    if (fence >= lines.size() || !IsFence(Trim(lines[fence]))) {
      base.problem = "the marker is not followed by a ``` block";
      outputs.push_back(base);
      continue;
    }
    std::vector<std::string> block;
    for (std::size_t j = fence + 1; j < lines.size() && !IsFence(Trim(lines[j])); ++j) {
      block.push_back(Trim(lines[j]));
    }
    std::smatch session_match;
    if (!std::regex_match(command, session_match, session)) {
      base.lines = block;
      outputs.push_back(base);
      continue;
    }
    base.working_dir = session_match[2].str();
    for (const std::string& line : block) {
      if (line.rfind("$ ", 0) == 0) {
        outputs.push_back(base);
        outputs.back().command = line.substr(2);
      } else if (outputs.empty() || outputs.back().line != base.line) {
        base.problem = "a session block must start with a \"$ COMMAND\" line";
        outputs.push_back(base);
        break;
      } else {
        outputs.back().lines.push_back(line);
      }
    }
  }
  return outputs;
}

std::vector<std::string> ShapeMismatches(const std::vector<std::string>& shown,
                                         const std::string& printed) {
  const std::vector<std::string> printed_lines = Lines(printed);
  std::vector<std::string> mismatches;
  std::size_t next = 0;
  for (const std::string& line : shown) {
    if (line.empty()) continue;
    std::string problem;
    const std::size_t found = FindShape(line, printed_lines, next, &problem);
    if (found == std::string::npos) {
      mismatches.push_back("shown but not printed (after printed line " + std::to_string(next) +
                           "): " + line);
      continue;
    }
    if (!problem.empty()) mismatches.push_back(problem);
    next = found + 1;
  }
  return mismatches;
}

std::string RunShell(const std::string& command, const fs::path& working_dir, int timeout_s) {
  // On lines of their own, so that a command ending in & cannot take the set-up with it.
  const std::string script = "cd '" + working_dir.string() + "' || exit 125\nexec 2>&1\n" + command;
  const ProcessResult run = RunProcess("/bin/sh", {"-c", script}, std::chrono::seconds(timeout_s));
  if (run.timed_out) {
    throw std::runtime_error("`" + command + "` did not finish in " + std::to_string(timeout_s) +
                             " s; it printed:\n" + run.out);
  }
  return run.out;
}

void PutInstalledProgramsOnPath() {
  struct Program {
    std::string name;
    std::string path_in_build_tree;
  };
  const std::vector<Program> programs = {
#include "installed_programs.inc"
  };
  std::string path;
  for (const Program& program : programs) {
    path += fs::path(BuiltProgram(program.path_in_build_tree)).parent_path().string() + ":";
  }
  const char* inherited = std::getenv("PATH");
  path += inherited != nullptr ? inherited : "/usr/bin:/bin";
  setenv("PATH", path.c_str(), 1);
}

std::string Where(const DocPage& page, const ShownOutput& output) {
  const bool in_docs = page.path.parent_path().filename() == "docs";
  return (in_docs ? "docs/" : "") + page.path.filename().string() + ":" +
         std::to_string(output.line) + ": `" + output.command + "`";
}

}  // namespace handpick::testing
