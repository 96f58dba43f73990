// A PNG encoder for rendered pictures, several times faster than stb_image_write's: one
// cheap filter for every row (Up) instead of trying all five per row, deflate_runs.h's coder
// instead of zlib's match search, and the rows coded in strips on several threads (each
// strip ends on a byte boundary, as a sync flush does, so their streams simply concatenate
// into one zlib stream, as pigz does).
#pragma once
#include <cstdint>
#include <vector>

#include "image/image.h"

namespace image {

struct PngEncodeOptions {
  int filter = 2;      // PNG filter type for every row: 0 none, 1 Sub, 2 Up, 4 Paeth
  unsigned threads = 0;  // 0: as many as the picture's size warrants, at most the cores
};

// The whole PNG file (RGB, or RGBA when the image has alpha; 8 bits per channel) in memory.
std::vector<uint8_t> encodePng(const Image& image, const PngEncodeOptions& options = {});

}  // namespace image
