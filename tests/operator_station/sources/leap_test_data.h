// Where the shared real Leap recordings are, and what their README says about them.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace handpick::sources::testing {

// One row of /work/shared/data/leap/README.md's table.
struct LeapRecordingFacts {
  const char* name;
  int frames;
};

inline const std::vector<LeapRecordingFacts>& LeapRecordings() {
  static const std::vector<LeapRecordingFacts> facts = {{"HandSplay-110fps", 288},
                                                        {"Waiting-110fps", 326},
                                                        {"brian", 500},
                                                        {"confidence-37fps", 530},
                                                        {"confidence-74fps", 1058},
                                                        {"confidence2-49fps", 171},
                                                        {"confidence2", 368},
                                                        {"grab", 374},
                                                        {"gun", 134},
                                                        {"pinch-half-res", 154},
                                                        {"pinch", 307},
                                                        {"rollAndPitchCropped", 662},
                                                        {"rollAndPitchWithEntry", 808},
                                                        {"test-paddle-rightwards", 367},
                                                        {"three-claps", 403},
                                                        {"waiting-short", 118},
                                                        {"wave", 111}};
  return facts;
}

// $HANDPICK_SOURCE_DIR/../shared/data/leap when it holds the recordings.
inline std::optional<std::filesystem::path> LeapDataDir() {
  const char* source_dir = std::getenv("HANDPICK_SOURCE_DIR");
  if (source_dir == nullptr) return std::nullopt;
  const auto dir = std::filesystem::path(source_dir) / ".." / "shared" / "data" / "leap";
  if (!std::filesystem::exists(dir / "wave.ndjson.gz")) return std::nullopt;
  return dir;
}

// The path of recording `name`, or skips the test saying why.
#define HANDPICK_LEAP_RECORDING_OR_SKIP(var, name)                                        \
  const auto var##_dir = ::handpick::sources::testing::LeapDataDir();                     \
  if (!var##_dir) {                                                                       \
    GTEST_SKIP() << "shared Leap recordings not found at $HANDPICK_SOURCE_DIR/../shared/" \
                    "data/leap (set HANDPICK_SOURCE_DIR to the repository root)";         \
  }                                                                                       \
  const std::filesystem::path var = *var##_dir / (std::string(name) + ".ndjson.gz")

// A fresh temporary directory for one test, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            Sanitize("handpick-sources-" + std::to_string(::getpid()) + "-" +
                     info->test_suite_name() + "-" + info->name());
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  // Parameterised test names contain '/'; keep one directory level.
  static std::string Sanitize(std::string name) {
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    return name;
  }
  std::filesystem::path path_;
};

}  // namespace handpick::sources::testing
