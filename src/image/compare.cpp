#include "image/compare.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace image {

Difference compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("image::compare: sizes differ");
  Difference d;
  uint64_t sum = 0, over = 0;
  size_t pixels = size_t(a.width) * a.height;
  for (size_t i = 0; i < pixels; ++i) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      int diff = std::abs(int(a.rgb[i * 3 + c]) - int(b.rgb[i * 3 + c]));
      sum += diff;
      largest = std::max(largest, diff);
    }
    over += largest > threshold;
    d.maxDifference = std::max(d.maxDifference, largest);
  }
  if (pixels) {
    d.meanAbsoluteError = double(sum) / double(pixels * 3);
    d.shareOver = double(over) / double(pixels);
  }
  return d;
}

Image differenceImage(const Image& a, const Image& b) {
  Image out{a.width, a.height, std::vector<uint8_t>(a.rgb.size())};
  for (size_t i = 0; i < size_t(a.width) * a.height; ++i) {
    int largest = 0, grey = 0;
    for (int c = 0; c < 3; ++c) {
      largest = std::max(largest, std::abs(int(a.rgb[i * 3 + c]) - int(b.rgb[i * 3 + c])));
      grey += a.rgb[i * 3 + c];
    }
    int base = grey / 3 * 3 / 10;
    out.rgb[i * 3] = uint8_t(std::min(255, base + largest * 4));
    out.rgb[i * 3 + 1] = out.rgb[i * 3 + 2] = uint8_t(base);
  }
  return out;
}

}  // namespace image
