// Mipmap chains for textures, made on the CPU so that every device gets the same levels.
#pragma once
#include <cstdint>
#include <vector>

namespace image {

enum class MipFilter {
  Box,         // each texel the mean of the 2x2 texels above it (what GL recommends)
  // Each texel a copy of one of the 2x2 above it: the one a nearest-filtered 2:1 blit samples,
  // the block's bottom-right as the image shows (rows are stored bottom-up, so the block's
  // first row, second column). What the reference images' WebGL generates (see
  // vkx3d::TextureFilter::Reference). It aliases: never the default.
  Nearest,
};

struct MipLevel {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// Levels 1.. down to 1x1 (level 0 is the image itself), each half the size of the one above
// (rounded down, at least 1).
std::vector<MipLevel> mipChain(const uint8_t* rgba, uint32_t width, uint32_t height,
                               MipFilter filter);

}  // namespace image
