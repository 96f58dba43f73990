#pragma once
#include <optional>
#include <span>
#include <string>

#include "image/image.h"

namespace image {

// false if the file could not be written.
bool writePng(const std::string& path, const Image& image);
// Output formats follow the file name: .png, .jpg or .jpeg (any case); "-" is a PNG on stdout.
enum class FileFormat { Png, Jpeg, Unknown };
FileFormat formatForPath(const std::string& path);
// writePng or writeJpeg (quality 95) by formatForPath; "-" writes the PNG to stdout.
bool writeImage(const std::string& path, const Image& image);
bool writeJpeg(const std::string& path, const Image& image, int quality = 95);

// Any 8-bit PNG; alpha is composited over black (as the reference images are compared).
std::optional<Image> readPng(const std::string& path);

// A PNG or JPEG as RGBA8 (grey expanded to r = g = b), with the channel count of the file.
struct Texels {
  uint32_t width = 0, height = 0, channels = 0;
  std::vector<uint8_t> rgba;
};
// nullopt with `why` set when the file cannot be read or decoded.
std::optional<Texels> readTexels(const std::string& path, std::string* why);
// The same for a file's bytes already in memory (a data: url, an image inside a .glb).
std::optional<Texels> decodeTexels(std::span<const uint8_t> file, std::string* why);

}  // namespace image
