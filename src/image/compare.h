// Image metrics as the reference README defines them (levels of 255, over R, G and B).
#pragma once
#include "image/image.h"

namespace image {

struct Difference {
  double meanAbsoluteError = 0;  // over all pixels and channels
  double shareOver = 0;          // fraction of pixels whose largest channel difference > threshold
  int maxDifference = 0;
};

// The images must have the same size.
Difference compare(const Image& a, const Image& b, int threshold = 16);

// Differences x4 in red over a dimmed grey copy of `a`.
Image differenceImage(const Image& a, const Image& b);

}  // namespace image
