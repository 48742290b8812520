// Data file search of shared/app/data_paths.h: the order of the directories, the source tree
// only for programs inside the build directory, and the installed layout found from the
// executable's own place; and the state folder of shared/app/state_directory.h.
#include "shared/app/data_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "shared/app/state_directory.h"

namespace {

namespace fs = std::filesystem;
using handpick::app::DataDirectories;
using handpick::app::DataSearchInputs;
using handpick::app::DefaultStateDirectory;
using handpick::app::FindDataFile;

DataSearchInputs InBuildTree() {
  DataSearchInputs in;
  in.executable = "/src/build/robot_server/server/robot_server";
  in.build_dir = "/src/build";
  in.source_data_dir = "/src/deploy";
  in.install_data_dir = "/usr/local/share/handpick";
  return in;
}

TEST(DataDirectoriesTest, BuildTreeProgramSearchesEnvThenSourceThenInstall) {
  DataSearchInputs in = InBuildTree();
  in.data_dir_env = "/opt/data";
  const std::vector<fs::path> expected = {"/opt/data", "/src/deploy",
                                          "/src/build/robot_server/share/handpick",
                                          "/usr/local/share/handpick"};
  EXPECT_EQ(DataDirectories(in), expected);
}

TEST(DataDirectoriesTest, InstalledProgramNeverLooksInTheSourceTree) {
  DataSearchInputs in = InBuildTree();
  in.executable = "/usr/bin/robot_server";
  const std::vector<fs::path> expected = {"/usr/share/handpick", "/usr/local/share/handpick"};
  EXPECT_EQ(DataDirectories(in), expected);
}

TEST(DataDirectoriesTest, SiblingOfTheBuildDirectoryIsNotInside) {
  DataSearchInputs in = InBuildTree();
  in.executable = "/src/build-other/robot_server";
  const auto dirs = DataDirectories(in);
  EXPECT_EQ(std::count(dirs.begin(), dirs.end(), fs::path("/src/deploy")), 0);
}

TEST(DataDirectoriesTest, DuplicatesAreRemoved) {
  DataSearchInputs in = InBuildTree();
  in.executable = "/usr/local/bin/robot_server";
  in.data_dir_env = "/usr/local/share/handpick/";
  const std::vector<fs::path> expected = {"/usr/local/share/handpick"};
  EXPECT_EQ(DataDirectories(in), expected);
}

class FindDataFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("handpick-data-paths-" + std::to_string(getpid()));
    fs::create_directories(root_ / "first" / "dds");
    fs::create_directories(root_ / "second" / "dds");
    std::ofstream(root_ / "second" / "dds" / "lan.xml") << "<CycloneDDS/>";
    std::ofstream(root_ / "first" / "dds" / "wifi-unicast.xml") << "<CycloneDDS/>";
    std::ofstream(root_ / "second" / "dds" / "wifi-unicast.xml") << "<CycloneDDS/>";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(FindDataFileTest, FirstDirectoryHoldingTheFileWins) {
  const std::vector<fs::path> dirs = {root_ / "first", root_ / "second"};
  EXPECT_EQ(FindDataFile("dds/wifi-unicast.xml", dirs), root_ / "first" / "dds/wifi-unicast.xml");
  EXPECT_EQ(FindDataFile("dds/lan.xml", dirs), root_ / "second" / "dds/lan.xml");
}

TEST_F(FindDataFileTest, MissingFileOrDirectoryIsNullopt) {
  EXPECT_EQ(FindDataFile("dds/secure.xml", {root_ / "first", root_ / "second"}), std::nullopt);
  EXPECT_EQ(FindDataFile("dds", {root_ / "first"}), std::nullopt);  // a directory, not a file
  EXPECT_EQ(FindDataFile("dds/lan.xml", {}), std::nullopt);
}

TEST(RequireDataFileTest, FindsTheShippedProfilesFromTheBuildTree) {
  // This test binary lies in the build directory, so the source tree's deploy/ is searched.
  EXPECT_TRUE(fs::exists(handpick::app::RequireDataFile("dds/lan.xml")));
  EXPECT_TRUE(fs::exists(handpick::app::RequireDataFile("config/robot.default.pbtxt")));
}

TEST(RequireDataFileTest, MissingFileNamesTheDirectoriesAndTheVariable) {
  try {
    handpick::app::RequireDataFile("dds/no-such-profile.xml");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("dds/no-such-profile.xml"), std::string::npos) << message;
    EXPECT_NE(message.find("HANDPICK_DATA_DIR"), std::string::npos) << message;
    EXPECT_NE(message.find("deploy"), std::string::npos) << message;
  }
}

TEST(DefaultStateDirectory, PrefersSystemdsFirstStateDirectory) {
  const char* home = std::getenv("HOME");
  const std::string saved_home = home != nullptr ? home : "";
  ::setenv("STATE_DIRECTORY", "/var/lib/handpick:/var/lib/other", 1);
  EXPECT_EQ(DefaultStateDirectory(), "/var/lib/handpick");
  ::unsetenv("STATE_DIRECTORY");
  ::setenv("XDG_STATE_HOME", "/home/u/.state", 1);
  EXPECT_EQ(DefaultStateDirectory(), "/home/u/.state/handpick");
  ::unsetenv("XDG_STATE_HOME");
  ::setenv("HOME", "/home/u", 1);
  EXPECT_EQ(DefaultStateDirectory(), "/home/u/.local/state/handpick");
  ::setenv("HOME", saved_home.c_str(), 1);
}

}  // namespace
