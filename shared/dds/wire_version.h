// The wire-version check: every sample carries the sender's WIRE_VERSION so an old and a new
// peer fail with a clear message instead of misreading each other.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "shared/dds/text_field.h"
#include "shared/dds/topic_traits.h"

namespace handpick::dds {

// This build's wire version (handpick::WIRE_VERSION in idl/handpick_common.idl).
inline constexpr std::uint32_t kWireVersion = handpick_WIRE_VERSION;

enum class WireCheck {
  kMatch,      // same contract: use the sample
  kPeerOlder,  // the sender runs an older build: drop the sample, update the sender
  kPeerNewer,  // the sender runs a newer build: drop the sample, update this program
};

// Compares a received wire version with this build's. Pure, no allocation.
constexpr WireCheck CheckWireVersion(std::uint32_t received) {
  if (received == kWireVersion) return WireCheck::kMatch;
  return received < kWireVersion ? WireCheck::kPeerOlder : WireCheck::kPeerNewer;
}

template <WireType T>
constexpr WireCheck CheckWireVersion(const T& sample) {
  return CheckWireVersion(sample.wire_version);
}

// "handpick_target_pose from robot 'arm1' has wire version 2, this program speaks 1: ..."
// with what to do; allocates, for a (rate-limited) log line or a Fault text.
std::string DescribeWireMismatch(std::uint32_t received, std::string_view topic,
                                 std::string_view robot_id);

template <WireType T>
std::string DescribeWireMismatch(const T& sample) {
  return DescribeWireMismatch(sample.wire_version, TopicTraits<T>::kName, TextOf(sample.robot_id));
}

// A zeroed sample with robot_id and this build's wire_version filled in. Returns it even when
// `robot_id` is too long (truncated); check with SetText() where that matters.
template <WireType T>
T MakeSample(std::string_view robot_id) {
  T sample{};
  SetText(sample.robot_id, robot_id);
  sample.wire_version = kWireVersion;
  return sample;
}

}  // namespace handpick::dds
