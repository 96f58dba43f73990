#pragma once
#include <optional>
#include <string>

#include "image/image.h"

namespace image {

// false if the file could not be written.
bool writePng(const std::string& path, const Image& image);
// Any 8-bit PNG; alpha is composited over black (as the reference images are compared).
std::optional<Image> readPng(const std::string& path);

}  // namespace image
