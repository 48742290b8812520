#include "operator_station/sources/ndjson_line_reader.h"

#include <cerrno>
#include <cstring>

namespace handpick::sources {

NdjsonLineReader::~NdjsonLineReader() {
  if (file_ != nullptr) gzclose(file_);
}

bool NdjsonLineReader::Open(const std::filesystem::path& path) {
  path_ = path;
  file_ = gzopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    error_ = path.string() + ": cannot open (" + std::strerror(errno) +
             "): check the path and the file's permissions";
    return false;
  }
  line_.reserve(std::size_t{1} << 16);
  return true;
}

bool NdjsonLineReader::Rewind() {
  chunk_pos_ = chunk_len_ = 0;
  line_number_ = 0;
  overlong_ = false;
  if (file_ == nullptr || gzrewind(file_) != 0) {
    SetError("cannot rewind the file");
    return false;
  }
  return true;
}

void NdjsonLineReader::SetError(const std::string& what) {
  error_ = path_.string() + ": after line " + std::to_string(line_number_) + ": " + what;
}

NdjsonLineReader::Fill NdjsonLineReader::FillChunk() {
  const int n = gzread(file_, chunk_.data(), static_cast<unsigned>(chunk_.size()));
  if (n > 0) {
    chunk_pos_ = 0;
    chunk_len_ = static_cast<std::size_t>(n);
    return Fill::kData;
  }
  int errnum = Z_OK;
  const char* message = gzerror(file_, &errnum);
  if (n == 0 && errnum == Z_OK) return Fill::kEnd;
  if (errnum == Z_BUF_ERROR) {
    SetError("the compressed data ends early (truncated gzip file): re-copy the recording");
  } else {
    SetError(std::string("the compressed data is corrupt (") + message +
             "): re-copy the recording");
  }
  return Fill::kError;
}

NdjsonLineReader::Status NdjsonLineReader::ReadLine(std::string_view* line) {
  if (file_ == nullptr) {
    SetError("not open");
    return Status::kError;
  }
  line_.clear();
  overlong_ = false;
  while (true) {
    if (chunk_pos_ == chunk_len_) {
      const Fill fill = FillChunk();
      if (fill == Fill::kError) return Status::kError;
      if (fill == Fill::kEnd) {
        if (line_.empty() && !overlong_) return Status::kEnd;
        break;  // a last line without a newline
      }
    }
    const char* begin = chunk_.data() + chunk_pos_;
    const auto* newline =
        static_cast<const char*>(std::memchr(begin, '\n', chunk_len_ - chunk_pos_));
    const std::size_t take =
        newline ? static_cast<std::size_t>(newline - begin) : chunk_len_ - chunk_pos_;
    if (!overlong_ && line_.size() + take <= kMaxLineBytes) {
      line_.append(begin, take);
    } else {
      overlong_ = true;
      line_.clear();
    }
    chunk_pos_ += take + (newline ? 1 : 0);
    if (newline) break;
  }
  ++line_number_;
  if (overlong_) return Status::kOverlong;
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  *line = line_;
  return Status::kLine;
}

}  // namespace handpick::sources
