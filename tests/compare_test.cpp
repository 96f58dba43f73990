#include <gtest/gtest.h>

#include <filesystem>

#include "image/compare.h"
#include "image/png.h"

using image::Image;

namespace {
Image solid(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b) {
  Image img{w, h, std::vector<uint8_t>(size_t(w) * h * 3)};
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    img.rgb[i * 3] = r;
    img.rgb[i * 3 + 1] = g;
    img.rgb[i * 3 + 2] = b;
  }
  return img;
}
}  // namespace

TEST(Compare, IdenticalImagesHaveNoError) {
  Image a = solid(4, 4, 10, 20, 30);
  image::Difference d = image::compare(a, a);
  EXPECT_EQ(d.meanAbsoluteError, 0.0);
  EXPECT_EQ(d.shareOver, 0.0);
  EXPECT_EQ(d.maxDifference, 0);
}

TEST(Compare, MeanAndShareOverThreshold) {
  Image a = solid(2, 2, 0, 0, 0), b = a;
  b.rgb[0] = 30;  // pixel 0, red off by 30 (> 16)
  b.rgb[4] = 12;  // pixel 1, green off by 12 (<= 16)
  image::Difference d = image::compare(a, b);
  EXPECT_DOUBLE_EQ(d.meanAbsoluteError, 42.0 / 12.0);
  EXPECT_DOUBLE_EQ(d.shareOver, 0.25);
  EXPECT_EQ(d.maxDifference, 30);
}

TEST(Compare, PngRoundTrip) {
  Image a = solid(3, 2, 1, 128, 255);
  a.rgb[5] = 7;
  auto path = (std::filesystem::temp_directory_path() / "vkx3d_roundtrip.png").string();
  ASSERT_TRUE(image::writePng(path, a));
  auto b = image::readPng(path);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->width, 3u);
  EXPECT_EQ(b->rgb, a.rgb);
  EXPECT_FALSE(image::writePng("/nonexistent-dir/x.png", a));
  EXPECT_FALSE(image::readPng("/nonexistent-dir/x.png"));
}
