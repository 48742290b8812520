// The user documentation cannot drift from the tree (issue 18): in README.md and docs/*.md every
// relative link and #anchor resolves, every build/... program named is a target of this build,
// every docs page is linked from the README, the README opens with its two commands, and every
// shown output block (<!-- output-of: ... -->, see docs_pages.h) is what the program prints
// today, by shape. The blocks of a whole session are checked by docs_session_output_test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/packaging/docs_pages.h"

namespace {

namespace fs = std::filesystem;
using handpick::testing::DocPage;

using handpick::testing::ReadText;
using handpick::testing::SourceDir;

std::string Relative(const fs::path& path) { return fs::relative(path, SourceDir()).string(); }

const std::vector<std::string> kBuildExecutables = {
#include "build_executables.inc"
};

TEST(DocsCheckTest, TheReadmeOpensWithTheTwoCommands) {
  const DocPage readme = handpick::testing::ReadDocPages(SourceDir()).front();
  const std::string opening =
      "# handpick\n\n```sh\n"
      "deploy/run-demo.sh     # run the main job: the whole system, simulated (no hardware "
      "needed)\n"
      "deploy/test.sh         # run every test from a fresh clone (installs packages, builds, "
      "ctest)\n```\n";
  EXPECT_EQ(readme.text.substr(0, opening.size()), opening);
}

TEST(DocsCheckTest, RelativeLinksAndAnchorsResolve) {
  int checked = 0;
  for (const DocPage& page : handpick::testing::ReadDocPages(SourceDir())) {
    for (const auto& link : handpick::testing::RelativeLinks(page.text)) {
      ++checked;
      const std::string where =
          Relative(page.path) + ":" + std::to_string(link.line) + ": (" + link.target + ")";
      const auto hash = link.target.find('#');
      const std::string file = link.target.substr(0, hash);
      const fs::path target = file.empty() ? page.path : page.path.parent_path() / file;
      if (!fs::exists(target)) {
        ADD_FAILURE() << where << ": no such file " << Relative(target);
        continue;
      }
      if (hash == std::string::npos) continue;
      ASSERT_EQ(target.extension(), ".md")
          << where << ": an #anchor into a file that is not a page";
      const std::string anchor = link.target.substr(hash + 1);
      const std::set<std::string> anchors = handpick::testing::HeadingAnchors(ReadText(target));
      EXPECT_TRUE(anchors.count(anchor) > 0)
          << where << ": no heading #" << anchor << " in " << Relative(target);
    }
  }
  EXPECT_GT(checked, 20) << "the pages have lost their links, or the link reader is broken";
}

TEST(DocsCheckTest, EveryDocsPageIsLinkedFromTheReadme) {
  const auto pages = handpick::testing::ReadDocPages(SourceDir());
  std::set<std::string> linked;
  for (const auto& link : handpick::testing::RelativeLinks(pages.front().text)) {
    linked.insert(link.target.substr(0, link.target.find('#')));
  }
  for (std::size_t i = 1; i < pages.size(); ++i) {
    EXPECT_TRUE(linked.count("docs/" + pages[i].path.filename().string()) > 0)
        << Relative(pages[i].path) << " is not linked from README.md";
  }
}

TEST(DocsCheckTest, NamedBuildProgramsAreTargetsOfThisBuild) {
  const std::set<std::string> executables(kBuildExecutables.begin(), kBuildExecutables.end());
  int checked = 0;
  for (const DocPage& page : handpick::testing::ReadDocPages(SourceDir())) {
    for (const std::string& program : handpick::testing::NamedBuildPrograms(page.text)) {
      ++checked;
      EXPECT_TRUE(executables.count(program) > 0)
          << Relative(page.path) << " names build/" << program
          << ", which this build does not make (moved or renamed?)";
    }
  }
  EXPECT_GT(checked, 10) << "the pages name no build/ programs any more, or the reader is broken";
}

TEST(DocsCheckTest, ShownOutputsAreWhatTheProgramsPrint) {
  handpick::testing::PutInstalledProgramsOnPath();
  // A command on the loopback profile sees only programs with this tag: none.
  setenv("HANDPICK_DDS_TAG", ("docs-check-" + std::to_string(getpid())).c_str(), 1);
  int checked = 0;
  for (const DocPage& page : handpick::testing::ReadDocPages(SourceDir())) {
    for (const auto& shown : handpick::testing::ShownOutputs(page.text)) {
      const std::string where = handpick::testing::Where(page, shown);
      EXPECT_EQ(shown.problem, "") << where;
      if (!shown.problem.empty() || shown.command.rfind("docs-check:", 0) == 0) continue;
      ++checked;
      const std::string printed =
          handpick::testing::RunShell(shown.command, SourceDir() / shown.working_dir, 60);
      for (const std::string& mismatch : handpick::testing::ShapeMismatches(shown.lines, printed)) {
        ADD_FAILURE() << where << ": " << mismatch << "\nprinted:\n" << printed;
      }
    }
  }
  EXPECT_GT(checked, 3) << "the output-of markers are gone, or the marker reader is broken";
}

}  // namespace
