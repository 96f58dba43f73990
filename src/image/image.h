// An 8-bit RGB picture, rows top to bottom.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace image {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3

  const uint8_t* pixel(uint32_t x, uint32_t y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

}  // namespace image
