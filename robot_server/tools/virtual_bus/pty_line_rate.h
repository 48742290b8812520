// The line rate the host program set on the pty, as the virtual bus sees it from the master.
#pragma once

#include <cstdint>

namespace handpick::hardware::dynamixel {

// Output rate of the terminal behind `master_fd` (a pty master reports its slave's settings),
// bit/s; 0 when it cannot be read.
std::uint32_t PtyLineRate(int master_fd);

}  // namespace handpick::hardware::dynamixel
