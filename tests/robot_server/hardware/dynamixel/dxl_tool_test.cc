// handpick-dxl against the handpick-virtual-bus program (started as a subprocess): scan finds
// the chain, read/write of named items in SI units, set-id, an unknown item is a usage error.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
  int exit_code = -1;
  std::string out;
};

Result RunCommand(const std::string& command) {
  Result result;
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) {
    result.out.append(buffer, n);
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class DxlToolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path bin = std::getenv("HANDPICK_BINARY_DIR");
    dxl_ = (bin / "robot_server/tools/dxl/handpick-dxl").string();
    dir_ = fs::temp_directory_path() / ("dxl_tool_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    link_ = (dir_ / "tty").string();
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    server_ = ::fork();
    if (server_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      const std::string program =
          (bin / "robot_server/tools/virtual_bus/handpick-virtual-bus").string();
      const std::string control = (dir_ / "control").string();
      ::execl(program.c_str(), program.c_str(), "--link", link_.c_str(), "--servos",
              "1:mx28-p1,2:mx28-p1,3:mx28-p2,4:ax12a", "--control", control.c_str(), nullptr);
      ::_exit(127);
    }
    ::close(out[1]);
    char line[256] = {};
    const ssize_t n = ::read(out[0], line, sizeof(line) - 1);  // the pty path, once serving
    ::close(out[0]);
    ASSERT_GT(n, 0) << "handpick-virtual-bus printed no pty path";
    EXPECT_EQ(std::string(line).rfind("/dev/pts/", 0), 0u) << line;
  }
  void TearDown() override {
    ::kill(server_, SIGTERM);
    int status = 0;
    ::waitpid(server_, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "virtual bus did not stop cleanly";
    EXPECT_FALSE(fs::exists(fs::symlink_status(link_))) << "the link was not removed";
    fs::remove_all(dir_);
  }
  std::string Dxl(const std::string& args) const {
    return dxl_ + " --device " + link_ + " --json " + args;
  }

  std::string dxl_;
  fs::path dir_;
  std::string link_;
  pid_t server_ = -1;
};

TEST_F(DxlToolTest, ScanFindsTheMixedChain) {
  const Result result = RunCommand(Dxl("scan --ids 0-6"));
  ASSERT_EQ(result.exit_code, 0) << result.out;
  const json found = json::parse(result.out);
  ASSERT_EQ(found.size(), 4u);
  std::map<int, std::string> models;
  for (const json& servo : found) models[servo["id"]] = servo["model"];
  EXPECT_EQ(models[1], "mx28-p1");
  EXPECT_EQ(models[3], "mx28-p2");
  EXPECT_EQ(models[4], "ax12a");
}

TEST_F(DxlToolTest, ReadAndWriteNamedItemsInSiUnits) {
  Result result = RunCommand(Dxl("read 3 present_position"));
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_NEAR(json::parse(result.out)["value"].get<double>(), 3.14159, 1e-3);  // tick 2048
  result = RunCommand(Dxl("--yes write 4 return_delay_time 100"));             // µs
  ASSERT_EQ(result.exit_code, 0) << result.out;
  EXPECT_EQ(json::parse(result.out)["raw"], 50);
  result = RunCommand(Dxl("read 4 return_delay_time"));
  EXPECT_EQ(json::parse(result.out)["value"].get<double>(), 100.0);
}

TEST_F(DxlToolTest, SetIdMovesTheServo) {
  ASSERT_EQ(RunCommand(Dxl("--yes set-id 2 7")).exit_code, 0);
  EXPECT_EQ(RunCommand(Dxl("--protocol 1 ping 7")).exit_code, 0);
  EXPECT_NE(RunCommand(Dxl("--protocol 1 ping 2")).exit_code, 0);
}

TEST_F(DxlToolTest, UnknownItemIsAUsageErrorAndMissingServoAFailure) {
  EXPECT_EQ(RunCommand(Dxl("read 1 no_such_item")).exit_code, 2);
  EXPECT_EQ(RunCommand(Dxl("--margin-us 2000 ping 9")).exit_code, 1);
}

TEST_F(DxlToolTest, HelpListsEveryCommand) {
  const Result result = RunCommand(dxl_ + " --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* command : {"scan", "ping", "info", "read", "write", "set-id", "set-baud",
                              "torque-off", "reboot", "--device", "--baud", "--json"}) {
    EXPECT_NE(result.out.find(command), std::string::npos) << command;
  }
}

}  // namespace
