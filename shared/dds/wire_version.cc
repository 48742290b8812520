#include "shared/dds/wire_version.h"

#include <fmt/format.h>

namespace handpick::dds {

std::string DescribeWireMismatch(std::uint32_t received, std::string_view topic,
                                 std::string_view robot_id) {
  const WireCheck check = CheckWireVersion(received);
  if (check == WireCheck::kMatch) return {};
  const char* advice = check == WireCheck::kPeerOlder
                           ? "the sender runs an older handpick build; update it"
                           : "the sender runs a newer handpick build; update this program";
  return fmt::format("{} sample for robot '{}' has wire version {}, this program speaks {}: {}",
                     topic, robot_id, received, kWireVersion, advice);
}

}  // namespace handpick::dds
