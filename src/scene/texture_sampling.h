// How a 2D texture node is sampled: its TextureProperties (X3D 18.4.9) where it has one, else
// the choices X_ITE makes without one, which the reference pictures show:
// - a texture under 16 texels on its longer side: the nearest texel, no mipmaps;
// - otherwise bilinear within trilinear mipmaps, repeatS and repeatT as REPEAT or CLAMP_TO_EDGE.
// With a TextureProperties, as X_ITE reads it:
// - generateMipMaps is FALSE by default, and without mipmaps a *_MIPMAP filter is its pixel filter;
// - DEFAULT and NICEST are AVG_PIXEL(_AVG_MIPMAP), FASTEST is NEAREST_PIXEL, and in a file of X3D 3.3
//   or older an unset filter is FASTEST (the default of those versions);
// - CLAMP is CLAMP_TO_EDGE.
// Where the spec and X_ITE differ, the spec: CLAMP_TO_BOUNDARY reads borderColor outside
// [0, 1] (X_ITE clamps to the edge).
#pragma once
#include <cstdint>

#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// X_ITE's size under which a texture without TextureProperties is read texel by texel.
inline constexpr uint32_t kNearestBelowSize = 16;

// Warns, at the TextureProperties, about each value it cannot honour (an unknown filter or
// boundary mode, a borderColor no Vulkan border colour gives, a borderWidth) and says what it
// uses instead.
TextureSampling textureSampling(const x3d::Texture2DNode& node, uint32_t width, uint32_t height,
                                x3d::Diagnostics& diagnostics);
// A cube map's: its TextureProperties' filters and mipmaps (the boundary modes do not apply,
// a cube is read across its faces), else `plain` as it is.
TextureSampling cubeSampling(const x3d::EnvironmentTextureNode& node, TextureSampling plain,
                             x3d::Diagnostics& diagnostics);

}  // namespace scene
