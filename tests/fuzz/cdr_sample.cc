#include "tests/fuzz/cdr_sample.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <algorithm>
#include <cstring>

namespace handpick::fuzz {

CdrEncoding TakeCdrEncoding(FuzzInput& input) {
  const auto header = input.Take<std::uint8_t>();
  return {.xcdr_version = (header & 1) ? 2u : 1u, .swap_bytes = (header & 2) != 0};
}

bool DecodeCdr(std::span<const std::uint8_t> bytes, CdrEncoding encoding,
               const dds_topic_descriptor_t& type, void* sample) {
  std::memset(sample, 0, type.m_size);
  if (bytes.empty()) return false;  // no sample has an empty serialisation
  // The normaliser swaps in place, so it works on a copy with a reader's slack behind it.
  std::vector<char> buffer(bytes.size() + kNormalizerSlackBytes, 0);
  std::copy(bytes.begin(), bytes.end(), buffer.begin());
  const auto size = static_cast<std::uint32_t>(bytes.size());
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(buffer.data(), &offset, size, encoding.swap_bytes,
                                encoding.xcdr_version, type.m_ops) == nullptr) {
    return false;
  }
  dds_istream_t stream;
  dds_istream_init(&stream, size, buffer.data(), encoding.xcdr_version);
  dds_stream_read(&stream, static_cast<char*>(sample), type.m_ops);
  dds_istream_fini(&stream);
  return true;
}

std::vector<std::uint8_t> EncodeCdr(const void* sample, const dds_topic_descriptor_t& type) {
  dds_ostream_t stream;
  dds_ostream_init(&stream, 0, 1);
  dds_stream_write(&stream, static_cast<const char*>(sample), type.m_ops);
  std::vector<std::uint8_t> bytes(stream.m_buffer, stream.m_buffer + stream.m_index);
  dds_ostream_fini(&stream);
  return bytes;
}

}  // namespace handpick::fuzz
