// An 8-bit RGB picture, rows top to bottom, with an alpha channel when it has one.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace image {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
  // width * height, straight (RGB not multiplied by it); empty: opaque. Only a render with a
  // transparent background (--background transparent) has one, and only PNGs keep it.
  std::vector<uint8_t> alpha;

  const uint8_t* pixel(uint32_t x, uint32_t y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

}  // namespace image
