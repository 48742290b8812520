// Standard base64 (RFC 4648 §4, with padding): the foxglove websocket protocol carries
// binary schemas (FileDescriptorSets) in JSON as base64.
#pragma once

#include <string>
#include <string_view>

namespace handpick::foxglove_bridge {

std::string Base64Encode(std::string_view bytes);

}  // namespace handpick::foxglove_bridge
