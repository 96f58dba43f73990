// Colour management of texture files: an image that embeds an ICC profile (PNG iCCP, JPEG
// APP2) is converted to sRGB, as browsers and image viewers show it; without one, or with an
// sRGB chunk, the bytes are taken as sRGB already.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace image {

// The embedded RGB ICC profile of a PNG or JPEG file, or empty.
std::vector<uint8_t> embeddedIccProfile(std::span<const uint8_t> file);

// Converts RGBA8 texels from `profile` to sRGB in place; false (texels untouched) when the
// profile is unusable.
bool convertToSrgb(const std::vector<uint8_t>& profile, std::vector<uint8_t>& rgba);

}  // namespace image
