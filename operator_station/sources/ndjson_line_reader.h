// Reads a newline-delimited file line by line, gzip-compressed or plain (zlib detects which),
// and tells a clean end from a truncated or corrupt compressed stream.
#pragma once

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace handpick::sources {

class NdjsonLineReader {
 public:
  enum class Status {
    kLine,      // *line holds the next line (without its newline)
    kOverlong,  // a line longer than kMaxLineBytes was skipped
    kEnd,       // clean end of the file
    kError,     // read error, corrupt or truncated data: error() says which
  };
  static constexpr std::size_t kMaxLineBytes = std::size_t{4} << 20;

  NdjsonLineReader() = default;
  ~NdjsonLineReader();
  NdjsonLineReader(const NdjsonLineReader&) = delete;
  NdjsonLineReader& operator=(const NdjsonLineReader&) = delete;

  // Opens `path`; false (and error()) when it cannot be opened.
  bool Open(const std::filesystem::path& path);
  // The next line; `*line` stays valid until the next call.
  Status ReadLine(std::string_view* line);
  // Goes back to the first line; false (and error()) when the file cannot be re-read.
  bool Rewind();

  // 1-based number of the line last returned (or skipped).
  std::int64_t line_number() const { return line_number_; }
  // What went wrong, with the file name and line.
  const std::string& error() const { return error_; }

 private:
  enum class Fill { kData, kEnd, kError };
  Fill FillChunk();
  void SetError(const std::string& what);

  gzFile file_ = nullptr;
  std::filesystem::path path_;
  std::vector<char> chunk_ = std::vector<char>(std::size_t{1} << 16);
  std::size_t chunk_pos_ = 0;
  std::size_t chunk_len_ = 0;
  std::string line_;
  bool overlong_ = false;
  std::int64_t line_number_ = 0;
  std::string error_;
};

}  // namespace handpick::sources
