// termios2 (exact rates, as the serial driver sets them) lives in <asm/termbits.h>, which
// clashes with <termios.h>: this file includes only the kernel header.
#include "robot_server/tools/virtual_bus/pty_line_rate.h"

#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace handpick::hardware::dynamixel {

std::uint32_t PtyLineRate(int master_fd) {
  struct termios2 tio {};
  if (ioctl(master_fd, TCGETS2, &tio) != 0) return 0;
  return tio.c_ospeed;
}

}  // namespace handpick::hardware::dynamixel
