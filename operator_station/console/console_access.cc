#include "operator_station/console/console_access.h"

#include <sys/stat.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "shared/app/state_directory.h"

namespace handpick::console {

web::AccessSettings WebAccessSettings(const config::OperatorConfig& config,
                                      const std::string& bind_address, bool token_on_loopback) {
  const config::WebAccessConfig& web = config.web_access();
  web::AccessSettings settings;
  settings.bind_address = bind_address;
  settings.token_on_loopback = token_on_loopback;
  settings.host_names.assign(web.host_names().begin(), web.host_names().end());
  settings.certificate_folder = app::DefaultStateDirectory() / "tls";
  if (web.has_tls_certificate_file() != web.has_tls_private_key_file()) {
    throw std::invalid_argument(
        "web_access: give both tls_certificate_file and tls_private_key_file, or neither (a "
        "self-signed pair is then made for addresses beyond loopback)");
  }
  if (web.has_tls_certificate_file()) {
    settings.tls_files = web::TlsFiles{.certificate_file = web.tls_certificate_file(),
                                       .private_key_file = web.tls_private_key_file()};
  }
  return settings;
}

void WriteUrlFile(const std::filesystem::path& url_file, const std::string& url) {
  std::error_code error;
  std::filesystem::create_directories(url_file.parent_path(), error);
  const mode_t old_mask = umask(077);  // the token is a secret: owner only
  std::ofstream out(url_file, std::ios::trunc);
  umask(old_mask);
  out << url << "\n";
  out.close();
  // A file left by an earlier start keeps its mode through the truncation: set it again.
  std::filesystem::permissions(
      url_file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write, error);
  if (!out || error) {
    throw std::runtime_error("cannot write " + url_file.string() +
                             " (check the state folder's permissions)");
  }
}

std::filesystem::path ConsoleUrlFile(bool read_only) {
  return app::DefaultStateDirectory() / (read_only ? "dashboard-url" : "console-url");
}

}  // namespace handpick::console
