# MCAP files (https://mcap.dev/spec): a chunked, indexed writer with zstd/lz4 compression and
# CRCs, and a sequential reader that tolerates files cut short. Written from the public spec.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HANDPICK_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(HANDPICK_LZ4 REQUIRED IMPORTED_TARGET liblz4)
handpick_library(handpick_mcap
  SOURCES
    byte_cursor.cc
    chunk_codec.cc
    mcap_reader.cc
    mcap_records.cc
    mcap_writer.cc
  DEPS PkgConfig::HANDPICK_ZSTD PkgConfig::HANDPICK_LZ4 ZLIB::ZLIB)
