// The frame stamp: each frame's counter and capture time drawn into its pixels, so a test
// can read them back after H.264 encoding, recording, decoding or a browser's <video>.
//
// Encoding (what any reader, e.g. a browser test reading a canvas, implements):
//   - The stamp is a grid of square cells of kStampCellPx × kStampCellPx pixels laid from the
//     picture's top-left corner, row-major, floor(width / kStampCellPx) cells per row.
//   - Each cell is one bit: white (luma 235, chroma neutral) = 1, black (luma 16) = 0.
//     Read a cell as the mean luma (or R+G+B / 3 on RGB) of its central half: > 128 = 1.
//   - kStampBits cells in order: a sync pair 1, 0; the 32-bit frame counter; the 64-bit capture
//     time (CLOCK_REALTIME microseconds since the Unix epoch, two's complement); an 8-bit check
//     (the XOR of the 12 bytes of counter and time, big-endian). Every field is most
//     significant bit first.
//   16-pixel cells on a 16-pixel grid match H.264 macroblocks, so a cell survives any
//   sensible bitrate as flat black or white. A 640-pixel-wide picture holds the stamp in its
//   top 48 rows; the smallest allowed (320 wide) in its top 96.
// Pure functions, no I/O.
#pragma once

#include <cstdint>
#include <optional>

namespace handpick::camera {

inline constexpr int kStampCellPx = 16;
inline constexpr int kStampBits = 2 + 32 + 64 + 8;

// What a stamp carries.
struct FrameStamp {
  std::uint32_t counter = 0;         // frames since the camera process started, from 0
  std::int64_t capture_time_us = 0;  // wall clock when the frame was captured
  bool operator==(const FrameStamp&) const = default;
};

// One 8-bit plane of a picture (I420's Y, U or V).
struct Plane {
  std::uint8_t* data = nullptr;
  int stride = 0;  // bytes between rows
  int width = 0;   // pixels
  int height = 0;  // rows
};

// Rows of the picture the stamp covers at `width` (0 when the picture is too narrow).
int StampHeightPx(int width);

// Draws `stamp` into an I420 picture: the cells into `luma`, neutral chroma under them into
// `u` and `v` (half size). Does nothing when the picture cannot hold the stamp.
void DrawStamp(const FrameStamp& stamp, const Plane& luma, const Plane& u, const Plane& v);

// Reads the stamp back from a luma (or grey) plane; nullopt when the sync pair or the check
// does not match (no stamp, or a picture too damaged to trust).
std::optional<FrameStamp> ReadStamp(const std::uint8_t* luma, int stride, int width, int height);

}  // namespace handpick::camera
