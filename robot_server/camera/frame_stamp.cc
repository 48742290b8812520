#include "robot_server/camera/frame_stamp.h"

#include <array>

namespace handpick::camera {
namespace {

constexpr std::uint8_t kLumaOne = 235;
constexpr std::uint8_t kLumaZero = 16;
constexpr std::uint8_t kChromaNeutral = 128;
constexpr int kPayloadBytes = 12;

using StampBits = std::array<bool, kStampBits>;

std::array<std::uint8_t, kPayloadBytes> PayloadBytes(const FrameStamp& stamp) {
  std::array<std::uint8_t, kPayloadBytes> bytes{};
  const auto time = static_cast<std::uint64_t>(stamp.capture_time_us);
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<std::uint8_t>(stamp.counter >> (24 - 8 * i));
  for (int i = 0; i < 8; ++i) bytes[4 + i] = static_cast<std::uint8_t>(time >> (56 - 8 * i));
  return bytes;
}

std::uint8_t Check(const std::array<std::uint8_t, kPayloadBytes>& bytes) {
  std::uint8_t check = 0;
  for (const std::uint8_t byte : bytes) check ^= byte;
  return check;
}

StampBits ToBits(const FrameStamp& stamp) {
  const auto bytes = PayloadBytes(stamp);
  StampBits bits{};
  bits[0] = true;
  bits[1] = false;
  int at = 2;
  for (const std::uint8_t byte : bytes) {
    for (int b = 7; b >= 0; --b) bits[at++] = ((byte >> b) & 1) != 0;
  }
  const std::uint8_t check = Check(bytes);
  for (int b = 7; b >= 0; --b) bits[at++] = ((check >> b) & 1) != 0;
  return bits;
}

// The value of `count` bits of `bits` from `from`, most significant first.
std::uint64_t BitsValue(const StampBits& bits, int from, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 1) | (bits[from + i] ? 1u : 0u);
  return value;
}

void FillRect(const Plane& plane, int x, int y, int size, std::uint8_t value) {
  for (int row = y; row < y + size && row < plane.height; ++row) {
    std::uint8_t* line = plane.data + static_cast<std::ptrdiff_t>(row) * plane.stride;
    for (int col = x; col < x + size && col < plane.width; ++col) line[col] = value;
  }
}

// Mean of the central half of cell `index` of a picture `width` wide.
int CellMean(const std::uint8_t* luma, int stride, int width, int index) {
  const int per_row = width / kStampCellPx;
  const int x0 = (index % per_row) * kStampCellPx + kStampCellPx / 4;
  const int y0 = (index / per_row) * kStampCellPx + kStampCellPx / 4;
  int sum = 0;
  for (int y = y0; y < y0 + kStampCellPx / 2; ++y) {
    for (int x = x0; x < x0 + kStampCellPx / 2; ++x)
      sum += luma[static_cast<std::ptrdiff_t>(y) * stride + x];
  }
  return sum / (kStampCellPx * kStampCellPx / 4);
}

}  // namespace

int StampHeightPx(int width) {
  const int per_row = width / kStampCellPx;
  if (per_row == 0) return 0;
  return (kStampBits + per_row - 1) / per_row * kStampCellPx;
}

void DrawStamp(const FrameStamp& stamp, const Plane& luma, const Plane& u, const Plane& v) {
  const int height = StampHeightPx(luma.width);
  if (height == 0 || height > luma.height) return;
  const int per_row = luma.width / kStampCellPx;
  const StampBits bits = ToBits(stamp);
  for (int i = 0; i < kStampBits; ++i) {
    const int x = (i % per_row) * kStampCellPx;
    const int y = (i / per_row) * kStampCellPx;
    FillRect(luma, x, y, kStampCellPx, bits[i] ? kLumaOne : kLumaZero);
    FillRect(u, x / 2, y / 2, kStampCellPx / 2, kChromaNeutral);
    FillRect(v, x / 2, y / 2, kStampCellPx / 2, kChromaNeutral);
  }
}

std::optional<FrameStamp> ReadStamp(const std::uint8_t* luma, int stride, int width, int height) {
  const int stamp_height = StampHeightPx(width);
  if (luma == nullptr || stamp_height == 0 || stamp_height > height) return std::nullopt;
  StampBits bits{};
  for (int i = 0; i < kStampBits; ++i) bits[i] = CellMean(luma, stride, width, i) > 128;
  if (!bits[0] || bits[1]) return std::nullopt;
  FrameStamp stamp;
  stamp.counter = static_cast<std::uint32_t>(BitsValue(bits, 2, 32));
  stamp.capture_time_us = static_cast<std::int64_t>(BitsValue(bits, 34, 64));
  if (BitsValue(bits, 98, 8) != Check(PayloadBytes(stamp))) return std::nullopt;
  return stamp;
}

}  // namespace handpick::camera
