// Runs the built handpick-kinematics program and checks its JSON output and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct ProgramRun {
  int exit_code = -1;
  std::string out;
};

class KinematicsCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* program = std::getenv("HANDPICK_KINEMATICS_PROGRAM");
    ASSERT_NE(program, nullptr) << "HANDPICK_KINEMATICS_PROGRAM is not set (run through ctest)";
    program_ = program;
  }

  // Runs the program with `args` (stderr discarded) and returns its stdout and exit code.
  ProgramRun Execute(const std::string& args) const {
    ProgramRun run;
    FILE* pipe = ::popen(("'" + program_ + "' " + args + " 2>/dev/null").c_str(), "r");
    if (pipe == nullptr) return run;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) run.out += buffer.data();
    const int status = ::pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
  }

  nlohmann::json Json(const ProgramRun& run) const { return nlohmann::json::parse(run.out); }

  std::string program_;
};

TEST_F(KinematicsCliTest, ForwardGivesPositionAndPitch) {
  const ProgramRun run = Execute("fk 0 0 0 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = Json(run);
  EXPECT_NEAR(json["position_m"][0].get<double>(), 0.519, 1e-12);
  EXPECT_NEAR(json["position_m"][1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(json["position_m"][2].get<double>(), 0.053, 1e-12);
  EXPECT_NEAR(json["pitch_deg"].get<double>(), 0.0, 1e-12);
}

TEST_F(KinematicsCliTest, InverseOfSeedPointAGivesTheOptimizedRow) {
  const ProgramRun run = Execute("ik -0.45 0.01 0.05 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = Json(run);
  EXPECT_TRUE(json["reachable"].get<bool>());
  const auto joints = json["joints_deg"];
  EXPECT_NEAR(joints[0].get<double>(), 178.7, 0.2);
  EXPECT_NEAR(joints[1].get<double>(), 32.4, 0.2);
  EXPECT_NEAR(joints[2].get<double>(), -70.3, 0.2);
  EXPECT_NEAR(joints[3].get<double>(), 37.9, 0.2);
  EXPECT_LE(json["error_m"].get<double>(), 1e-9);
}

TEST_F(KinematicsCliTest, ForwardOfInverseRoundTripsThroughTheProgram) {
  const auto ik = Json(Execute("ik 0.1 0.3 0.12 --pitch -20 --from 90,45,-90,45 --json"));
  ASSERT_TRUE(ik["reachable"].get<bool>());
  std::string joints;
  for (const auto& j : ik["joints_deg"]) joints += " " + std::to_string(j.get<double>());
  const auto fk = Json(Execute("fk" + joints + " --json"));
  EXPECT_NEAR(fk["position_m"][0].get<double>(), 0.1, 1e-6);  // to_string keeps 6 decimals
  EXPECT_NEAR(fk["position_m"][1].get<double>(), 0.3, 1e-6);
  EXPECT_NEAR(fk["position_m"][2].get<double>(), 0.12, 1e-6);
  EXPECT_NEAR(fk["pitch_deg"].get<double>(), -20, 1e-4);
}

TEST_F(KinematicsCliTest, UnreachableTargetExitsThreeWithAReason) {
  const ProgramRun run = Execute("ik 1 0 0 --json");
  EXPECT_EQ(run.exit_code, 3);
  const auto json = Json(run);
  EXPECT_FALSE(json["reachable"].get<bool>());
  EXPECT_EQ(json["reason"].get<std::string>(), "out_of_reach");
  EXPECT_FALSE(json["message"].get<std::string>().empty());
}

TEST_F(KinematicsCliTest, CandidatesExplainEveryBranch) {
  const ProgramRun run = Execute("ik 0 0.34 0.09 --candidates --json");
  ASSERT_EQ(run.exit_code, 0);
  const auto candidates = Json(run)["candidates"];
  ASSERT_EQ(candidates.size(), 4u);
  int selected = 0;
  for (const auto& candidate : candidates) {
    EXPECT_FALSE(candidate["verdict"].get<std::string>().empty());
    selected += candidate["selected"].get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(selected, 1);
  EXPECT_EQ(candidates[1]["verdict"].get<std::string>(), "joint_limit");
}

TEST_F(KinematicsCliTest, HumanReadableOutputByDefault) {
  const ProgramRun run = Execute("ik 0 0.34 0.09 --candidates");
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("reachable"), std::string::npos);
  EXPECT_NE(run.out.find("selected"), std::string::npos);
  EXPECT_NE(run.out.find("outside its limits"), std::string::npos);
}

TEST_F(KinematicsCliTest, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(Execute("fk 1 2 3").exit_code, 2);
  EXPECT_EQ(Execute("ik 0 0.3 0.1 --from 1,2,3").exit_code, 2);
  EXPECT_EQ(Execute("ik 0 0.3 0.1 --from 1,2,x,4").exit_code, 2);
  EXPECT_EQ(Execute("ik 0 0.3 nan --json").exit_code, 2);
  EXPECT_EQ(Execute("").exit_code, 2);
}

TEST_F(KinematicsCliTest, PrintConfigShowsTheArm) {
  const ProgramRun run = Execute("--print-config");
  ASSERT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("wrist_pitch"), std::string::npos);
  EXPECT_NE(run.out.find("correctness_tolerance_m"), std::string::npos);
}

TEST_F(KinematicsCliTest, SemanticallyBadArmConfigIsRefused) {
  const std::string path = ::testing::TempDir() + "/kinematics_cli_bad_arm.pbtxt";
  FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs("arm { elbow { alpha_deg: 30 } }\n", file);
  std::fclose(file);
  EXPECT_EQ(Execute("--config '" + path + "' fk 0 0 0 0").exit_code, 2);
  std::remove(path.c_str());
}

}  // namespace
