// The frame stamp drawn into an I420 picture reads back exactly, rejects pictures without one,
// and survives the grey noise a lossy encoder adds.
#include "robot_server/camera/frame_stamp.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace handpick::camera {
namespace {

struct I420Picture {
  int width;
  int height;
  std::vector<std::uint8_t> y, u, v;
  I420Picture(int w, int h)
      : width(w), height(h), y(w * h, 90), u(w * h / 4, 60), v(w * h / 4, 200) {}
  Plane Y() { return {y.data(), width, width, height}; }
  Plane U() { return {u.data(), width / 2, width / 2, height / 2}; }
  Plane V() { return {v.data(), width / 2, width / 2, height / 2}; }
};

TEST(FrameStamp, ReadsBackWhatWasDrawn) {
  I420Picture picture(640, 480);
  const FrameStamp stamp{0xDEADBEEFu, 1'766'000'000'123'456};
  DrawStamp(stamp, picture.Y(), picture.U(), picture.V());
  EXPECT_EQ(ReadStamp(picture.y.data(), 640, 640, 480), stamp);
  EXPECT_EQ(StampHeightPx(640), 48);
  EXPECT_EQ(picture.u[0], 128) << "chroma under the stamp is neutral, so cells stay grey";
  EXPECT_EQ(picture.y[640 * 100], 90) << "below the stamp the picture is untouched";
}

TEST(FrameStamp, FitsTheSmallestAllowedPicture) {
  I420Picture picture(320, 240);
  const FrameStamp stamp{7, -5};
  DrawStamp(stamp, picture.Y(), picture.U(), picture.V());
  EXPECT_EQ(ReadStamp(picture.y.data(), 320, 320, 240), stamp);
  EXPECT_EQ(StampHeightPx(320), 96);
}

TEST(FrameStamp, APictureWithoutAStampReadsAsNone) {
  I420Picture picture(640, 480);
  EXPECT_FALSE(ReadStamp(picture.y.data(), 640, 640, 480).has_value());
  EXPECT_FALSE(ReadStamp(nullptr, 640, 640, 480).has_value());
  EXPECT_FALSE(ReadStamp(picture.y.data(), 8, 8, 8).has_value()) << "too small to hold one";
}

TEST(FrameStamp, ADamagedBitFailsTheCheck) {
  I420Picture picture(640, 480);
  DrawStamp({12345, 678910}, picture.Y(), picture.U(), picture.V());
  // Invert cell 40 (a time bit): the check byte no longer matches.
  for (int y = 0; y < kStampCellPx; ++y) {
    for (int x = 0; x < kStampCellPx; ++x) {
      std::uint8_t& pixel = picture.y[(y + 16) * 640 + x];
      pixel = pixel > 128 ? 16 : 235;
    }
  }
  EXPECT_FALSE(ReadStamp(picture.y.data(), 640, 640, 480).has_value());
}

TEST(FrameStamp, SurvivesCodingNoise) {
  I420Picture picture(640, 480);
  const FrameStamp stamp{99, 1'766'000'000'000'000};
  DrawStamp(stamp, picture.Y(), picture.U(), picture.V());
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(-40, 40);
  for (std::uint8_t& pixel : picture.y)
    pixel = static_cast<std::uint8_t>(std::clamp(pixel + noise(rng), 0, 255));
  EXPECT_EQ(ReadStamp(picture.y.data(), 640, 640, 480), stamp);
}

}  // namespace
}  // namespace handpick::camera
