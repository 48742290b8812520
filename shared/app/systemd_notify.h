// The systemd service notification protocol (sd_notify) without libsystemd: one datagram per
// message to the AF_UNIX socket named by $NOTIFY_SOCKET. Lets robot_server run as
// Type=notify with WatchdogSec=, so systemd restarts it when its control loop stops.
#pragma once

#include <sys/socket.h>
#include <sys/un.h>

#include <cstdint>
#include <string_view>

namespace handpick::app {

// Result of one notification.
enum class NotifyStatus {
  kSent,      // the datagram went out
  kDisabled,  // not started by systemd with notify (no NOTIFY_SOCKET), or no watchdog
  kNotDue,    // watchdog: less than half the interval since the last keep-alive
  kFailed,    // the socket refused the datagram (systemd gone, queue full)
};

class SystemdNotifier {
 public:
  // `socket_path`: $NOTIFY_SOCKET ("" = disabled; a leading '@' is the abstract namespace).
  // `watchdog_interval_us`: $WATCHDOG_USEC (0 = no watchdog). Opens the socket (start-up).
  SystemdNotifier(std::string_view socket_path, std::int64_t watchdog_interval_us);
  // From $NOTIFY_SOCKET, $WATCHDOG_USEC and $WATCHDOG_PID (a watchdog meant for another
  // process is ignored).
  static SystemdNotifier FromEnvironment();
  ~SystemdNotifier();
  SystemdNotifier(SystemdNotifier&& other) noexcept;
  SystemdNotifier& operator=(SystemdNotifier&&) = delete;
  SystemdNotifier(const SystemdNotifier&) = delete;
  SystemdNotifier& operator=(const SystemdNotifier&) = delete;

  bool enabled() const { return fd_ >= 0; }
  std::int64_t watchdog_interval_us() const { return watchdog_interval_us_; }

  // "READY=1": start-up finished (Type=notify units count as started from here).
  NotifyStatus Ready();
  // "STOPPING=1": a clean shutdown began.
  NotifyStatus Stopping();
  // "WATCHDOG=1" when half the watchdog interval has passed since the last one (steady clock,
  // microseconds). Call it every control cycle while healthy: it never blocks or allocates.
  NotifyStatus PetWatchdogIfDue(std::int64_t now_us);

  // Sends `message` as is (e.g. "STATUS=tracking"). Non-blocking, no allocation.
  NotifyStatus Send(std::string_view message);

 private:
  int fd_ = -1;
  sockaddr_un address_{};
  socklen_t address_length_ = 0;
  std::int64_t watchdog_interval_us_ = 0;
  std::int64_t last_pet_us_ = 0;
  bool petted_ = false;
};

}  // namespace handpick::app
