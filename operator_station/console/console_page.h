// The console's single self-contained page (HTML, CSS and JavaScript in one file, embedded at
// build time; it fetches nothing but its own WebSocket).
#pragma once

#include <string>

namespace handpick::console {

// The page; `read_only` removes every control (the dashboard) before it is served.
std::string ConsolePage(bool read_only);

}  // namespace handpick::console
