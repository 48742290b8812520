// Fuzz target: bytes as a recording file (plain or gzip, possibly truncated or corrupt)
// through the line reader and then the Leap frame decoder, as the recording source reads
// them. The reader must end with kEnd or kError (never loop), and every line it returns must
// be within its length limit and contain no newline.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <string_view>

#include "operator_station/sources/leap_json_decoder.h"
#include "operator_station/sources/ndjson_line_reader.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using handpick::sources::NdjsonLineReader;

// An in-memory file holding `bytes`, opened by path like a recording on disk; -1 on failure.
int MemoryFile(const std::uint8_t* bytes, std::size_t size) {
  const int fd = memfd_create("handpick-fuzz-recording", 0);
  if (fd < 0) return -1;
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = write(fd, bytes + written, size - written);
    if (n <= 0) {
      close(fd);
      return -1;
    }
    written += static_cast<std::size_t>(n);
  }
  return fd;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = MemoryFile(data, size);
  HANDPICK_FUZZ_CHECK(fd >= 0, "memfd for the fuzz input");
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  NdjsonLineReader reader;
  HANDPICK_FUZZ_CHECK(reader.Open(path), "the reader opens an existing file");
  handpick::sources::LeapJsonDecoder decoder(handpick::sources::HandPreference::kPreferRight);
  handpick::hand::HandFrame frame;
  handpick::sources::LeapServiceGestures gestures;
  std::string_view line;
  NdjsonLineReader::Status status;
  std::size_t lines = 0;
  while ((status = reader.ReadLine(&line)) == NdjsonLineReader::Status::kLine ||
         status == NdjsonLineReader::Status::kOverlong) {
    // gzip expands at most ~1032:1, so a bounded input gives a bounded number of lines.
    HANDPICK_FUZZ_CHECK(++lines <= 1100 * (size + 1), "the reader makes progress and ends");
    if (status == NdjsonLineReader::Status::kOverlong) continue;
    HANDPICK_FUZZ_CHECK(line.size() <= NdjsonLineReader::kMaxLineBytes, "line within the limit");
    HANDPICK_FUZZ_CHECK(line.find('\n') == std::string_view::npos, "a line holds no newline");
    decoder.Decode(line, &frame, &gestures);
  }
  if (status == NdjsonLineReader::Status::kError) {
    HANDPICK_FUZZ_CHECK(!reader.error().empty(), "a failed read says why");
  }
  close(fd);
  return 0;
}
