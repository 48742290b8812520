#include "shared/mcap/chunk_codec.h"

#include <lz4frame.h>
#include <zstd.h>

namespace handpick::mcap {
namespace {

// zstd level 3 (its default) and lz4's fast default keep recording cheap on the station.
constexpr int kZstdLevel = 3;

}  // namespace

struct ChunkCodec::Contexts {
  ZSTD_CCtx* zstd_compress = ZSTD_createCCtx();
  ZSTD_DCtx* zstd_decompress = ZSTD_createDCtx();
  LZ4F_dctx* lz4_decompress = nullptr;

  Contexts() { LZ4F_createDecompressionContext(&lz4_decompress, LZ4F_VERSION); }
  ~Contexts() {
    ZSTD_freeCCtx(zstd_compress);
    ZSTD_freeDCtx(zstd_decompress);
    LZ4F_freeDecompressionContext(lz4_decompress);
  }
};

std::string_view CompressionName(Compression compression) {
  switch (compression) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    case Compression::kNone:
      break;
  }
  return "";
}

std::optional<Compression> ParseCompression(std::string_view name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  return std::nullopt;
}

ChunkCodec::ChunkCodec() : contexts_(std::make_unique<Contexts>()) {}
ChunkCodec::~ChunkCodec() = default;

bool ChunkCodec::Compress(Compression compression, std::string_view in, std::string* out) {
  if (compression == Compression::kNone) {
    out->assign(in);
    return true;
  }
  if (compression == Compression::kZstd) {
    out->resize(ZSTD_compressBound(in.size()));
    const std::size_t n = ZSTD_compressCCtx(contexts_->zstd_compress, out->data(), out->size(),
                                            in.data(), in.size(), kZstdLevel);
    if (ZSTD_isError(n)) return false;
    out->resize(n);
    return true;
  }
  LZ4F_preferences_t preferences{};
  preferences.frameInfo.contentSize = in.size();
  out->resize(LZ4F_compressFrameBound(in.size(), &preferences));
  const std::size_t n =
      LZ4F_compressFrame(out->data(), out->size(), in.data(), in.size(), &preferences);
  if (LZ4F_isError(n)) return false;
  out->resize(n);
  return true;
}

bool ChunkCodec::Decompress(Compression compression, std::string_view in,
                            std::size_t uncompressed_size, std::string* out) {
  if (compression == Compression::kNone) {
    if (in.size() != uncompressed_size) return false;
    out->assign(in);
    return true;
  }
  out->resize(uncompressed_size);
  if (compression == Compression::kZstd) {
    const std::size_t n = ZSTD_decompressDCtx(contexts_->zstd_decompress, out->data(), out->size(),
                                              in.data(), in.size());
    return !ZSTD_isError(n) && n == uncompressed_size;
  }
  LZ4F_resetDecompressionContext(contexts_->lz4_decompress);
  std::size_t produced = 0;
  std::size_t consumed = 0;
  for (;;) {
    std::size_t dst_size = out->size() - produced;
    std::size_t src_size = in.size() - consumed;
    const std::size_t hint = LZ4F_decompress(contexts_->lz4_decompress, out->data() + produced,
                                             &dst_size, in.data() + consumed, &src_size, nullptr);
    if (LZ4F_isError(hint)) return false;
    produced += dst_size;
    consumed += src_size;
    if (hint == 0) return produced == uncompressed_size;  // frame complete
    if (src_size == 0 && dst_size == 0) return false;     // no progress: truncated frame
  }
}

}  // namespace handpick::mcap
