#include "robot_server/tools/virtual_bus/virtual_bus_server.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/eventfd.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "robot_server/tools/virtual_bus/fault_commands.h"
#include "robot_server/tools/virtual_bus/pty_line_rate.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware::dynamixel {
namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void Throw(const std::string& what) {
  throw std::runtime_error("virtual bus: " + what + ": " + std::strerror(errno));
}

void CloseFd(int* fd) {
  if (*fd >= 0) ::close(*fd);
  *fd = -1;
}

void WriteAll(int fd, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n > 0) {
      bytes = bytes.subspan(static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EAGAIN) {
      pollfd pfd{fd, POLLOUT, 0};
      ::poll(&pfd, 1, 10);
    } else if (n < 0 && errno != EINTR) {
      return;  // the client went away; the next request starts afresh
    }
  }
}

}  // namespace

VirtualBusServer::VirtualBusServer(VirtualBusOptions options)
    : options_(std::move(options)),
      bus_(options_.servos, options_.seed, options_.baud),
      decoder_(PacketKind::kInstruction, ProtocolFilter::kBoth) {
  if (options_.arm_gravity) {
    const config::RobotConfig arm = config::LoadRobotConfig(options_.robot_config);
    bus_.CarryArm(arm.servo_bus(), GeometryOf(arm.arm()));
  }
}

VirtualBusServer::~VirtualBusServer() { Stop(); }

void VirtualBusServer::Start() {
  char name[128] = {};
  termios raw{};
  cfmakeraw(&raw);
  if (::openpty(&master_fd_, &slave_fd_, name, &raw, nullptr) != 0) Throw("openpty failed");
  slave_path_ = name;
  ::fcntl(master_fd_, F_SETFL, ::fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(master_fd_, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave_fd_, F_SETFD, FD_CLOEXEC);
  if (!options_.link_path.empty()) {
    std::error_code ignored;
    std::filesystem::remove(options_.link_path, ignored);
    if (::symlink(slave_path_.c_str(), options_.link_path.c_str()) != 0) {
      Throw("cannot create the link " + options_.link_path + " -> " + slave_path_);
    }
  }
  OpenControlSocket();
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  last_advance_ = Clock::now();
  running_ = true;
  thread_ = std::thread([this] { Serve(); });
}

void VirtualBusServer::OpenControlSocket() {
  if (options_.control_path.empty()) return;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (options_.control_path.size() >= sizeof(address.sun_path)) {
    errno = ENAMETOOLONG;
    Throw("control socket path too long");
  }
  std::strcpy(address.sun_path, options_.control_path.c_str());
  ::unlink(options_.control_path.c_str());
  control_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (control_fd_ < 0 ||
      ::bind(control_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(control_fd_, 4) != 0) {
    Throw("cannot listen on control socket " + options_.control_path);
  }
}

void VirtualBusServer::Stop() {
  if (running_.exchange(false)) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof(one));
    thread_.join();
  }
  if (!options_.link_path.empty() && !slave_path_.empty()) ::unlink(options_.link_path.c_str());
  if (control_fd_ >= 0) ::unlink(options_.control_path.c_str());
  for (int* fd : {&master_fd_, &slave_fd_, &control_fd_, &client_fd_, &wake_fd_}) CloseFd(fd);
}

std::string VirtualBusServer::Command(std::string_view line) {
  std::lock_guard lock(mutex_);
  return ApplyFaultCommand(bus_, line);
}

void VirtualBusServer::WithBus(const std::function<void(VirtualServoBus&)>& action) {
  std::lock_guard lock(mutex_);
  action(bus_);
}

std::chrono::nanoseconds VirtualBusServer::WireTime(std::size_t bytes) const {
  if (!options_.pace_wire_time) return {};
  return std::chrono::nanoseconds(static_cast<std::int64_t>(bytes * 10 * 1e9 / options_.baud));
}

void VirtualBusServer::SleepUntil(Clock::time_point when) const {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(when.time_since_epoch());
  const timespec deadline{static_cast<time_t>(ns.count() / 1000000000),
                          static_cast<long>(ns.count() % 1000000000)};
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

void VirtualBusServer::Serve() {
  ::prctl(PR_SET_TIMERSLACK, 1UL);  // return delays are tens of microseconds
  std::array<std::uint8_t, 512> buffer{};
  while (running_) {
    pollfd fds[4] = {{master_fd_, POLLIN, 0},
                     {wake_fd_, POLLIN, 0},
                     {control_fd_, POLLIN, 0},
                     {client_fd_, POLLIN, 0}};
    if (::poll(fds, 4, 20) < 0 && errno != EINTR) return;
    if (fds[0].revents & POLLIN) {
      const ssize_t n = ::read(master_fd_, buffer.data(), buffer.size());
      if (n > 0) ServeBytes({buffer.data(), static_cast<std::size_t>(n)});
    }
    if ((fds[2].revents & POLLIN) || (fds[3].revents & (POLLIN | POLLHUP))) ServeControl();
    AdvancePhysics();
  }
}

void VirtualBusServer::AdvancePhysics() {
  const auto now = Clock::now();
  std::lock_guard lock(mutex_);
  bus_.Advance(std::chrono::duration<double>(now - last_advance_).count());
  last_advance_ = now;
}

void VirtualBusServer::ServeBytes(std::span<const std::uint8_t> bytes) {
  arrival_ = Clock::now();
  if (options_.echo) WriteAll(master_fd_, bytes);
  decoder_.Feed(bytes);
  Packet instruction;
  for (DecodeEvent event; (event = decoder_.Next(&instruction)) != DecodeEvent::kNeedMore;) {
    if (event == DecodeEvent::kPacket) Answer(instruction);
  }
}

void VirtualBusServer::Answer(const Packet& instruction) {
  AdvancePhysics();
  {
    std::lock_guard lock(mutex_);
    if (options_.emulate_baud) bus_.set_line_baud(PtyLineRate(master_fd_));
    bus_.Handle(instruction, &plan_);
    for (std::size_t i = 0; i < plan_.count; ++i) {
      bus_.Corrupt({plan_.replies[i].frame.data(), plan_.replies[i].size});
    }
  }
  // The request occupied the line for its wire time; each reply follows its return delay.
  std::array<std::uint8_t, kMaxFrameBytes> frame{};
  Clock::time_point line_free = std::max(arrival_, Clock::now()) +
                                WireTime(EncodeFrame(instruction, PacketKind::kInstruction, frame));
  for (std::size_t i = 0; i < plan_.count; ++i) {
    const PlannedReply& reply = plan_.replies[i];
    line_free += std::chrono::microseconds(reply.delay_us) + WireTime(reply.size);
    SleepUntil(line_free);
    WriteAll(master_fd_, {reply.frame.data(), reply.size});
  }
  arrival_ = line_free;
}

void VirtualBusServer::ServeControl() {
  if (client_fd_ < 0 && control_fd_ >= 0) {
    client_fd_ = ::accept4(control_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    return;
  }
  char chunk[256];
  const ssize_t n = ::read(client_fd_, chunk, sizeof(chunk));
  if (n <= 0) {
    if (n == 0 || (errno != EAGAIN && errno != EINTR)) CloseFd(&client_fd_);
    client_line_.clear();
    return;
  }
  client_line_.append(chunk, static_cast<std::size_t>(n));
  for (std::size_t end; (end = client_line_.find('\n')) != std::string::npos;) {
    const std::string answer = Command(client_line_.substr(0, end)) + "\n";
    client_line_.erase(0, end + 1);
    WriteAll(client_fd_, {reinterpret_cast<const std::uint8_t*>(answer.data()), answer.size()});
  }
}

}  // namespace handpick::hardware::dynamixel
