// A DDS sample from raw bytes the way a Cyclone reader builds it: the bytes are taken as the
// CDR serialisation of the type, checked by Cyclone's normaliser (sizes, bounded strings,
// booleans, enums) and deserialised into the C struct. Also the reverse, for seed corpora.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tests/fuzz/fuzz_input.h"

namespace handpick::fuzz {

// How the bytes are encoded: the CDR representation and byte order of the sending host.
struct CdrEncoding {
  std::uint32_t xcdr_version = 1;  // 1 or 2
  bool swap_bytes = false;         // the sender's byte order differs from this host's
};

// Cyclone 0.10.2's normaliser, swapping XCDR2 data, can write up to this many bytes past the
// size it is given (tests/shared/dds/cdr_normalizer_bounds_test.cc measures it). Its own reader
// never feels it: a received sample's buffer is sized for the whole payload, the 4-byte
// encapsulation header included, and that header is kept apart. A copy checked here must
// carry the same slack, or the stray bytes land on the next heap chunk's header.
inline constexpr std::size_t kNormalizerSlackBytes = 4;

// One header byte: bit 0 the XCDR version, bit 1 the byte order.
CdrEncoding TakeCdrEncoding(FuzzInput& input);

// Deserialises `bytes` into `*sample` (zeroed first); false when Cyclone's normaliser refuses
// them, as a reader drops such a sample.
bool DecodeCdr(std::span<const std::uint8_t> bytes, CdrEncoding encoding,
               const dds_topic_descriptor_t& type, void* sample);

// The XCDR1 little-endian serialisation of `sample` (a seed for the corpus).
std::vector<std::uint8_t> EncodeCdr(const void* sample, const dds_topic_descriptor_t& type);

template <typename Sample>
bool DecodeCdr(std::span<const std::uint8_t> bytes, CdrEncoding encoding,
               const dds_topic_descriptor_t& type, Sample* sample) {
  return DecodeCdr(bytes, encoding, type, static_cast<void*>(sample));
}

}  // namespace handpick::fuzz
