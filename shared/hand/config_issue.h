// A configuration issue found by the hand module's semantic checks (no file position: the
// loader has already merged files; the field path says where).
#pragma once

#include <string>
#include <utility>

#include "shared/config/config_loader.h"

namespace handpick::hand {

inline config::ConfigIssue FieldIssue(std::string field, std::string reason) {
  config::ConfigIssue issue;
  issue.field = std::move(field);
  issue.reason = std::move(reason);
  return issue;
}

}  // namespace handpick::hand
