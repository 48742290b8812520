#include "tests/faults/fault_rig.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "robot_server/hardware/dynamixel/servo_channels.h"
#include "shared/config/config_loader.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "tests/support/dds_test_env.h"
#include "tests/support/system_launch.h"

namespace handpick::fault_testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int ConnectOnce(const std::filesystem::path& socket_path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, socket_path.c_str(), sizeof(address.sun_path) - 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd >= 0 && ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0) {
    return fd;
  }
  if (fd >= 0) ::close(fd);
  return -1;
}

bool IsLastLine(const std::string& line) { return line == "ok" || line.rfind("error:", 0) == 0; }

}  // namespace

VirtualBusControl::VirtualBusControl(const std::filesystem::path& socket,
                                     std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while ((fd_ = ConnectOnce(socket)) < 0) {
    if (Clock::now() > deadline) {
      throw std::runtime_error("cannot connect to the virtual bus control socket " +
                               socket.string());
    }
    std::this_thread::sleep_for(20ms);
  }
}

VirtualBusControl::~VirtualBusControl() {
  if (fd_ >= 0) ::close(fd_);
}

std::string VirtualBusControl::Command(const std::string& line) {
  const std::string text = line + "\n";
  if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    return "error: write to the control socket failed";
  }
  return ReadAnswer();
}

std::string VirtualBusControl::ReadAnswer() {
  std::string answer;
  const auto deadline = Clock::now() + 10s;
  while (Clock::now() < deadline) {
    for (std::size_t end; (end = buffered_.find('\n')) != std::string::npos;) {
      const std::string line = buffered_.substr(0, end);
      buffered_.erase(0, end + 1);
      answer += line + "\n";
      if (IsLastLine(line)) return answer;
    }
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 100) <= 0) continue;
    char chunk[512];
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n <= 0) break;
    buffered_.append(chunk, static_cast<std::size_t>(n));
  }
  return answer + "error: no answer from the virtual bus";
}

std::map<int, ServoTruth> ParseBusStatus(const std::string& status) {
  std::map<int, ServoTruth> servos;
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string word, model;
    int id = -1;
    ServoTruth truth;
    if (!(in >> word) || word != "id" || !(in >> id >> model)) continue;
    for (std::string key; in >> key;) {
      if (key == "position") in >> truth.position_ticks;
      if (key == "goal") in >> truth.goal_ticks;
      if (key == "torque") in >> truth.torque;
    }
    servos[id] = truth;
  }
  return servos;
}

std::vector<double> TicksToJointRad(const std::map<int, ServoTruth>& truth, bool goals) {
  const config::RobotConfig config = config::LoadRobotConfig(std::nullopt);
  const hardware::dynamixel::ServoChannels channels =
      hardware::dynamixel::ChannelsFromConfig(config.servo_bus());
  std::vector<double> joints;
  for (const auto& channel : channels) {
    const auto found = truth.find(channel.id);
    if (found == truth.end()) return {};
    const long ticks = goals ? found->second.goal_ticks : found->second.position_ticks;
    joints.push_back(channel.TicksToJoint(static_cast<std::int32_t>(ticks)));
  }
  return joints;
}

std::unique_ptr<ChildProcess> StartControlledBus(const std::filesystem::path& link,
                                                 const std::filesystem::path& control,
                                                 const std::vector<std::string>& extra) {
  std::filesystem::remove(link);
  std::vector<std::string> args{"--link", link.string(), "--control", control.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  auto bus = std::make_unique<ChildProcess>(system_testing::VirtualBusProgram(), args);
  if (!bus->ReadLine(30s) || !std::filesystem::exists(link)) {
    throw std::runtime_error("handpick-virtual-bus did not create " + link.string());
  }
  return bus;
}

CommandSender::CommandSender(std::uint32_t domain, const std::string& robot_id)
    : participant_(dds::MakeParticipant(handpick::testing::LoopbackFlags(domain))),
      writer_(participant_),
      robot_id_(robot_id),
      session_id_(static_cast<std::uint64_t>(dds::WallClockMicros())) {}

bool CommandSender::WaitForRobot(std::chrono::milliseconds timeout) const {
  return writer_.WaitForMatched(1, timeout).ok();
}

bool CommandSender::Send(handpick_CommandKind kind) {
  auto command = dds::MakeSample<handpick_OperatorCommand>(robot_id_);
  dds::SetText(command.station_id, "fault-test");
  command.session_id = session_id_;
  command.seq = ++seq_;
  command.kind = kind;
  command.time_us = dds::WallClockMicros();
  return writer_.Write(command).ok();
}

double MaxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = a.size() == b.size() ? 0.0 : INFINITY;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

std::vector<double> JointValues(const handpick_JointState& state, bool goals) {
  std::vector<double> values;
  for (const handpick_ServoState& joint : state.joints) {
    values.push_back(goals ? joint.goal_rad : joint.position_rad);
  }
  return values;
}

}  // namespace handpick::fault_testing
