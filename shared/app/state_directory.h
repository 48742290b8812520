// Where a handpick program keeps what must outlive it (the robot's pick journal, the console's
// TLS certificate): one rule for every program on either computer.
#pragma once

#include <filesystem>

namespace handpick::app {

// $STATE_DIRECTORY (systemd StateDirectory=, its first entry), else $XDG_STATE_HOME/handpick,
// else ~/.local/state/handpick, else /tmp/handpick-state.
std::filesystem::path DefaultStateDirectory();

}  // namespace handpick::app
