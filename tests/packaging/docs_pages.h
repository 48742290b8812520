// Reading the user documentation (README.md and docs/*.md) for the checks that keep it true:
// its relative links and their #anchors, the build/... program paths it names, and the output
// blocks it shows. A shown block is marked by the line before its fence:
//   <!-- output-of: COMMAND -->                 the block is what COMMAND prints (sh, source dir)
//   <!-- output-of: session [in DIR] -->        "$ COMMAND" lines, each followed by its output
//   <!-- output-of: docs-check: NAME -->        the output of a scenario the test defines
// Output is compared by shape: fixed text and JSON keys must match, numbers may differ, "…"
// stands for any text, and a log line may be shown without its time stamp and level.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace handpick::testing {

// $HANDPICK_SOURCE_DIR (ctest sets it), else the working directory.
std::filesystem::path SourceDir();

// The whole file; throws std::runtime_error when it cannot be read.
std::string ReadText(const std::filesystem::path& path);

struct DocPage {
  std::filesystem::path path;  // absolute
  std::string text;
};

// README.md and every docs/*.md of the source tree, sorted by path.
std::vector<DocPage> ReadDocPages(const std::filesystem::path& source_dir);

struct DocLink {
  int line = 0;
  std::string target;  // as written: path, path#anchor or #anchor
};

// Links outside code spans and code blocks that are not URLs (no scheme, no mailto:).
std::vector<DocLink> RelativeLinks(const std::string& markdown);

// The #anchor of every heading, as GitHub makes them (lower case, punctuation dropped, spaces to
// hyphens, "-1", "-2" for repeats).
std::set<std::string> HeadingAnchors(const std::string& markdown);

// Every build/... path whose last part looks like a program (no dot, no wildcard, no trailing
// slash), with "build/" removed.
std::set<std::string> NamedBuildPrograms(const std::string& markdown);

struct ShownOutput {
  int line = 0;             // of the marker
  std::string command;      // a shell command, or "docs-check: NAME"
  std::string working_dir;  // relative to the source dir ("" = the source dir)
  std::vector<std::string> lines;
  std::string problem;  // a malformed marker: what is wrong
};

std::vector<ShownOutput> ShownOutputs(const std::string& markdown);

// How `printed` differs from what is shown: each shown line must be printed, in order; numbers
// may differ (a line that is only a number, an exit code, may not); a JSON line must have the
// same keys at every level. Empty when it matches.
std::vector<std::string> ShapeMismatches(const std::vector<std::string>& shown,
                                         const std::string& printed);

// Runs `command` with /bin/sh in `working_dir`, stderr merged into stdout, and returns the
// output. Throws std::runtime_error when it outlives `timeout_s`.
std::string RunShell(const std::string& command, const std::filesystem::path& working_dir,
                     int timeout_s);

// Puts the folders of every program handpick installs (HANDPICK_PROGRAMS), as built in this
// build tree, first on this process's PATH: a command shown as `handpick-monitor ...` runs the
// build's program.
void PutInstalledProgramsOnPath();

// Where each shown output's problems are reported: "docs/cli.md:40: `COMMAND`".
std::string Where(const DocPage& page, const ShownOutput& output);

}  // namespace handpick::testing
