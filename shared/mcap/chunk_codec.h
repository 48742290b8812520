// Chunk compression of MCAP files: zstd (frame) and lz4 (frame format), as the MCAP spec
// names them "zstd" and "lz4"; "" is uncompressed. Keeps its compression contexts and
// output buffers between chunks so steady-state recording does not allocate.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace handpick::mcap {

enum class Compression { kNone, kZstd, kLz4 };

// The record's compression string: "", "zstd", "lz4".
std::string_view CompressionName(Compression compression);
// Accepts the record strings and, for command lines, "none".
std::optional<Compression> ParseCompression(std::string_view name);

class ChunkCodec {
 public:
  ChunkCodec();
  ~ChunkCodec();
  ChunkCodec(const ChunkCodec&) = delete;
  ChunkCodec& operator=(const ChunkCodec&) = delete;

  // Replaces `out` with `in` compressed; false when the library fails (out of memory).
  bool Compress(Compression compression, std::string_view in, std::string* out);
  // Replaces `out` with `in` decompressed; false when the data is corrupt or does not
  // decompress to exactly `uncompressed_size` bytes.
  bool Decompress(Compression compression, std::string_view in, std::size_t uncompressed_size,
                  std::string* out);

 private:
  struct Contexts;
  std::unique_ptr<Contexts> contexts_;
};

}  // namespace handpick::mcap
