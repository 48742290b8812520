#include "shared/app/systemd_notify.h"

#include <unistd.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace handpick::app {
namespace {

// $name as a non-negative integer, or 0 when unset or not a number.
std::int64_t EnvInteger(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) return 0;
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  return (end != text && *end == '\0' && value > 0) ? value : 0;
}

}  // namespace

SystemdNotifier::SystemdNotifier(std::string_view socket_path, std::int64_t watchdog_interval_us) {
  if (socket_path.empty()) return;
  if (socket_path.size() >= sizeof(address_.sun_path)) {
    throw std::invalid_argument("NOTIFY_SOCKET '" + std::string(socket_path) +
                                "' is longer than a unix socket path may be");
  }
  address_.sun_family = AF_UNIX;
  std::memcpy(address_.sun_path, socket_path.data(), socket_path.size());
  if (address_.sun_path[0] == '@') address_.sun_path[0] = '\0';  // abstract namespace
  address_length_ = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_path.size());
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) {
    throw std::runtime_error("cannot create the systemd notification socket: " +
                             std::string(std::strerror(errno)));
  }
  watchdog_interval_us_ = watchdog_interval_us;
}

SystemdNotifier SystemdNotifier::FromEnvironment() {
  const char* socket_path = std::getenv("NOTIFY_SOCKET");
  std::int64_t watchdog_us = EnvInteger("WATCHDOG_USEC");
  const std::int64_t watchdog_pid = EnvInteger("WATCHDOG_PID");
  if (watchdog_pid != 0 && watchdog_pid != static_cast<std::int64_t>(::getpid())) watchdog_us = 0;
  return SystemdNotifier(socket_path == nullptr ? "" : socket_path, watchdog_us);
}

SystemdNotifier::~SystemdNotifier() {
  if (fd_ >= 0) ::close(fd_);
}

SystemdNotifier::SystemdNotifier(SystemdNotifier&& other) noexcept
    : fd_(other.fd_),
      address_(other.address_),
      address_length_(other.address_length_),
      watchdog_interval_us_(other.watchdog_interval_us_),
      last_pet_us_(other.last_pet_us_),
      petted_(other.petted_) {
  other.fd_ = -1;
}

NotifyStatus SystemdNotifier::Send(std::string_view message) {
  if (fd_ < 0) return NotifyStatus::kDisabled;
  const ssize_t sent = ::sendto(fd_, message.data(), message.size(), MSG_NOSIGNAL | MSG_DONTWAIT,
                                reinterpret_cast<const sockaddr*>(&address_), address_length_);
  return sent == static_cast<ssize_t>(message.size()) ? NotifyStatus::kSent : NotifyStatus::kFailed;
}

NotifyStatus SystemdNotifier::Ready() { return Send("READY=1"); }

NotifyStatus SystemdNotifier::Stopping() { return Send("STOPPING=1"); }

NotifyStatus SystemdNotifier::PetWatchdogIfDue(std::int64_t now_us) {
  if (fd_ < 0 || watchdog_interval_us_ <= 0) return NotifyStatus::kDisabled;
  // Half the interval, as sd_watchdog_enabled(3) recommends, leaves room for a late cycle.
  if (petted_ && now_us - last_pet_us_ < watchdog_interval_us_ / 2) return NotifyStatus::kNotDue;
  const NotifyStatus status = Send("WATCHDOG=1");
  if (status == NotifyStatus::kSent) {
    last_pet_us_ = now_us;
    petted_ = true;
  }
  return status;
}

}  // namespace handpick::app
