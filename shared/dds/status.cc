#include "shared/dds/status.h"

#include <fmt/format.h>

namespace handpick::dds {

std::string Status::ToString() const {
  if (ok()) return "OK";
  std::string where(operation_);
  if (topic_[0] != '\0') where += fmt::format(" on {}", topic_);
  return fmt::format("{} failed: {} (code {})", where, message(), code_);
}

dds_return_t ThrowIfError(dds_return_t rc, std::string_view what_failed,
                          std::string_view what_to_do) {
  if (rc >= 0) return rc;
  throw DdsError(fmt::format("{}: {} (DDS return code {}); {}", what_failed, dds_strretcode(rc), rc,
                             what_to_do),
                 rc);
}

}  // namespace handpick::dds
