// The PNG encoder (png_encode.h): what it writes decodes to the picture it was given, for every
// filter, one strip or several, and sizes that do not split evenly. Its deflate coder
// (deflate_runs.h) is checked against zlib's inflate, the strictest common decoder.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <zlib.h>

#include "image/deflate_runs.h"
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

// zlib's raw inflate of `stream`; empty unless it ends the stream exactly at its last byte.
std::optional<std::vector<uint8_t>> inflateRaw(const std::vector<uint8_t>& stream, size_t expected) {
  std::vector<uint8_t> out(expected + 1);
  z_stream z{};
  if (inflateInit2(&z, -15) != Z_OK) return std::nullopt;
  z.next_in = const_cast<uint8_t*>(stream.data());
  z.avail_in = uInt(stream.size());
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  const int result = inflate(&z, Z_FINISH);
  const bool whole = result == Z_STREAM_END && z.avail_in == 0;
  out.resize(z.total_out);
  inflateEnd(&z);
  if (!whole) return std::nullopt;
  return out;
}

// Data of the kinds the coder handles differently: runs of every length around its
// minimum and maximum, literals, noise that only a stored block holds, and block edges.
std::vector<uint8_t> mixed(size_t size, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<uint8_t> data;
  while (data.size() < size) {
    switch (random() % 4) {
      case 0: data.insert(data.end(), 1 + random() % 300, uint8_t(random() % 3)); break;  // a run
      case 1: data.insert(data.end(), 3 + random() % 4, uint8_t(random())); break;  // near the minimum
      case 2:
        for (unsigned n = random() % 50; n > 0; --n) data.push_back(uint8_t(random() % 8));  // literals
        break;
      default:
        for (unsigned n = random() % 2000; n > 0; --n) data.push_back(uint8_t(random()));  // noise
    }
  }
  data.resize(size);
  return data;
}

}  // namespace

TEST(Deflate, ZlibInflatesEveryKindOfDataToItself) {
  for (size_t size : {0, 1, 2, 4, 5, 9, 1000, 65535, 65536, 65540, 300000})
    for (unsigned seed = 0; seed < 4; ++seed) {
      std::vector<uint8_t> data = mixed(size, seed);
      std::vector<uint8_t> stream;
      image::deflateRuns(data.data(), data.size(), true, stream);
      auto back = inflateRaw(stream, data.size());
      ASSERT_TRUE(back) << size << " bytes, seed " << seed;
      EXPECT_TRUE(*back == data) << size << " bytes, seed " << seed;
    }
}

TEST(Deflate, ExtremesCodeToWhatTheyShould) {
  const std::vector<uint8_t> zeros(200000, 0), one(1, 7);
  std::vector<uint8_t> noise(200000);
  std::mt19937 random(1);
  for (uint8_t& b : noise) b = uint8_t(random());
  // Byte counts in a Fibonacci series, shuffled: the optimal code would be 22 bits deep, past
  // deflate's limit of 15.
  std::vector<uint8_t> skewed;
  for (uint32_t b = 0, count = 1, previous = 1; b < 22; ++b, count += previous, previous = count - previous)
    skewed.insert(skewed.end(), count, uint8_t(b));
  std::shuffle(skewed.begin(), skewed.end(), random);
  const std::vector<uint8_t>* cases[] = {&zeros, &one, &noise, &skewed};
  for (const std::vector<uint8_t>* data : cases) {
    std::vector<uint8_t> stream;
    image::deflateRuns(data->data(), data->size(), true, stream);
    auto back = inflateRaw(stream, data->size());
    ASSERT_TRUE(back) << data->size();
    EXPECT_TRUE(*back == *data);
    if (data == &zeros) {
      EXPECT_LT(stream.size(), 1000u);  // 776 runs of 258
    }
    if (data == &skewed) {
      EXPECT_LT(stream.size(), skewed.size() / 2);  // about 2 bits a byte
    }
    if (data == &noise) {
      EXPECT_LE(stream.size(), noise.size() + 5 * 4);  // stored, 5 bytes a block
    }
  }
}

TEST(Deflate, PiecesConcatenateIntoOneStream) {
  // As the PNG strips do: every piece but the last ends byte-aligned and not final; a run at
  // the start of a piece copies nothing from the piece before.
  std::vector<uint8_t> data = mixed(250000, 9);
  for (size_t cut : {size_t(1), size_t(70000), size_t(249999)}) {
    std::vector<uint8_t> stream;
    image::deflateRuns(data.data(), cut, false, stream);
    image::deflateRuns(data.data() + cut, data.size() - cut, true, stream);
    auto back = inflateRaw(stream, data.size());
    ASSERT_TRUE(back) << "cut at " << cut;
    EXPECT_TRUE(*back == data) << "cut at " << cut;
  }
}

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
  EXPECT_LT(one.size(), 40000u);  // of 6 MB: a run of 258 bytes codes in a few bits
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

// A picture is written whole or not at all, and nothing else is left beside it: a new one, one
// written over another, and JPEGs alike. A FIFO named like a picture is written into, not
// replaced by a file (a pipe to another program).
TEST(Png, WritingLeavesOnlyThePictureAndWritesIntoAFifo) {
  auto dir = testing_support::testTempDir("vkx3d_png_test") / "whole";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  image::Image first = pattern(64, 48, 1), second = pattern(64, 48, 2);
  const std::string png = (dir / "a.png").string(), jpg = (dir / "b.jpg").string();
  ASSERT_TRUE(image::writePng(png, first));
  ASSERT_TRUE(image::writePng(png, second));
  auto back = image::readPng(png);
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->rgb == second.rgb) << "the second picture replaced the first";
  ASSERT_TRUE(image::writeJpeg(jpg, first, 90));
  ASSERT_TRUE(image::writeJpeg(jpg, second, 90));
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.png", "b.jpg"})) << "no temporary file left beside them";

  const std::string fifo = (dir / "pipe.png").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::vector<uint8_t> read;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    read.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
  EXPECT_TRUE(image::writePng(fifo, first));
  reader.join();
  EXPECT_EQ(read, image::encodePng(first)) << "the PNG went through the pipe";
  EXPECT_EQ(std::filesystem::status(fifo).type(), std::filesystem::file_type::fifo) << "still a FIFO";
}

// A picture with alpha is an RGBA PNG (colour type 6) that decodes to its colours and alpha,
// with every filter (Sub and Paeth reach 4 bytes back, not 3) and in strips.
TEST(Png, APictureWithAlphaIsAnRgbaPng) {
  image::Image img = pattern(61, 37, 3);
  img.alpha.resize(size_t(61) * 37);
  for (size_t i = 0; i < img.alpha.size(); ++i) img.alpha[i] = uint8_t(i * 7);
  auto dir = testing_support::testTempDir("vkx3d_png_test");
  for (int filter : {0, 1, 2, 4})
    for (unsigned threads : {1u, 3u}) {
      std::vector<uint8_t> png = image::encodePng(img, {.filter = filter, .threads = threads});
      ASSERT_GT(png.size(), 26u);
      EXPECT_EQ(png[25], 6) << "IHDR colour type RGBA";
      auto path = dir / ("alpha_" + std::to_string(filter) + "_" + std::to_string(threads) + ".png");
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
      std::string why;
      auto back = image::readTexels(path.string(), &why);
      ASSERT_TRUE(back) << why;
      ASSERT_EQ(back->channels, 4u);
      bool same = true;
      for (size_t i = 0; i < img.alpha.size(); ++i)
        same = same && back->rgba[i * 4] == img.rgb[i * 3] && back->rgba[i * 4 + 1] == img.rgb[i * 3 + 1] &&
               back->rgba[i * 4 + 2] == img.rgb[i * 3 + 2] && back->rgba[i * 4 + 3] == img.alpha[i];
      EXPECT_TRUE(same) << "filter " << filter << " threads " << threads;
    }
}
