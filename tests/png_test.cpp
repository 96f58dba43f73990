// The PNG encoder (png_encode.h): what it writes decodes to the picture it was given, for every
// filter, one strip or several, and sizes that do not split evenly.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "image/png.h"
#include "image/png_encode.h"
#include "test_support.h"

namespace {

image::Image pattern(uint32_t w, uint32_t h, unsigned seed) {
  image::Image img{w, h, std::vector<uint8_t>(size_t(w) * h * 3)};
  std::mt19937 random(seed);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = &img.rgb[(size_t(y) * w + x) * 3];
      // Flat areas, gradients and noise: what rendered pictures hold.
      p[0] = uint8_t(x < w / 2 ? 40 : x * 255 / w);
      p[1] = uint8_t(y * 255 / h);
      p[2] = uint8_t(y > h / 2 ? random() : 200);
    }
  return img;
}

std::optional<image::Image> roundTrip(const std::vector<uint8_t>& png) {
  auto path = testing_support::testTempDir("vkx3d_png_test") / "out.png";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
                                              std::streamsize(png.size()));
  return image::readPng(path.string());
}

}  // namespace

TEST(Png, EveryFilterAndStripCountDecodesToThePicture) {
  for (auto [w, h] : {std::pair{1u, 1u}, {7u, 3u}, {613u, 409u}}) {
    image::Image img = pattern(w, h, w);
    for (int filter : {0, 1, 2, 4})
      for (unsigned threads : {1u, 3u}) {
        auto back = roundTrip(image::encodePng(img, {.filter = filter, .threads = threads}));
        ASSERT_TRUE(back) << w << "x" << h << " filter " << filter << " threads " << threads;
        EXPECT_EQ(back->width, w);
        EXPECT_EQ(back->height, h);
        EXPECT_TRUE(back->rgb == img.rgb) << w << "x" << h << " filter " << filter << " threads " << threads;
      }
  }
}

TEST(Png, StripsDoNotChangeTheStreamMuch) {
  // A flat 1920x1080 picture compresses to almost nothing, in one strip or many.
  image::Image flat{1920, 1080, std::vector<uint8_t>(size_t(1920) * 1080 * 3, 128)};
  auto one = image::encodePng(flat, {.threads = 1});
  auto four = image::encodePng(flat, {.threads = 4});
  EXPECT_LT(one.size(), 40000u);  // of 6 MB: zlib level 1 codes a 258-byte match in about a byte
  EXPECT_LT(four.size(), one.size() + 1000);
  auto back = roundTrip(four);
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->rgb == flat.rgb);
}

TEST(Png, WritePngWritesWhatReadPngReads) {
  image::Image img = pattern(300, 200, 5);
  auto path = testing_support::testTempDir("vkx3d_png_test") / "write.png";
  ASSERT_TRUE(image::writePng(path.string(), img));
  auto back = image::readPng(path.string());
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->rgb == img.rgb);
  EXPECT_FALSE(image::writePng("/nonexistent-dir/x.png", img));
}
