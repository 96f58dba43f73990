// app/frame_writer: frames encoded on the writer's thread while the next one is pushed, in
// order, each file whole; no device needed (so it runs under ThreadSanitizer too).
#include <gtest/gtest.h>

#include <filesystem>

#include "app/frame_writer.h"
#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

image::Image frame(uint32_t w, uint32_t h, uint8_t level) {
  return {w, h, std::vector<uint8_t>(size_t(w) * h * 3, level)};
}

}  // namespace

TEST(FrameWriter, WritesEveryFrameOfAPatternInOrder) {
  const std::filesystem::path dir = testTempDir("vkx3d_frame_writer_test");
  const std::string pattern = (dir / "f_%03d.png").string();
  std::string error;
  std::unique_ptr<FrameWriter> writer = FrameWriter::open(pattern, 320, 200, 30, &error);
  ASSERT_TRUE(writer) << error;
  // Big enough that each PNG is encoded in strips on several threads of its own.
  for (uint32_t k = 0; k < 6; ++k) writer->push(frame(1280, 720, uint8_t(40 * k)), k);
  ASSERT_TRUE(writer->finish(&error)) << error;
  for (uint32_t k = 0; k < 6; ++k) {
    auto read = image::readPng(framePath(pattern, k));
    ASSERT_TRUE(read) << framePath(pattern, k);
    EXPECT_EQ(read->width, 1280u);
    EXPECT_EQ(read->rgb.front(), uint8_t(40 * k)) << "frame " << k;
  }
  EXPECT_GT(writer->encodeSeconds(), 0.0);
}

TEST(FrameWriter, AFrameThatCannotBeWrittenIsAnError) {
  std::string error;
  std::unique_ptr<FrameWriter> writer =
      FrameWriter::open("/nonexistent/folder/f_%d.png", 64, 48, 30, &error);
  if (!writer) {  // refused at open: also a clear error
    EXPECT_FALSE(error.empty());
    return;
  }
  writer->push(frame(64, 48, 10), 0);
  EXPECT_FALSE(writer->finish(&error));
  EXPECT_NE(error.find("/nonexistent/folder"), std::string::npos) << error;
}
