// The access settings of the console, the dashboard and the Foxglove server from the
// configuration's web_access, for the address they are bound to (shared/web/access_setup.h),
// and the file that tells scripts where to open them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "handpick/config/operator.pb.h"
#include "shared/web/access_setup.h"

namespace handpick::console {

// `token_on_loopback`: the operator's console needs its token even on 127.0.0.1 (any web page
// the operator visits could reach it); the read-only dashboard only beyond loopback.
// Throws std::invalid_argument when web_access names a certificate without its key or back.
web::AccessSettings WebAccessSettings(const config::OperatorConfig& config,
                                      const std::string& bind_address, bool token_on_loopback);

// Writes `url` (with its token) to `url_file`, readable by its owner only, for scripts and
// tests; throws std::runtime_error when it cannot.
void WriteUrlFile(const std::filesystem::path& url_file, const std::string& url);

// <state folder>/console-url, or dashboard-url for the read-only dashboard.
std::filesystem::path ConsoleUrlFile(bool read_only);

}  // namespace handpick::console
