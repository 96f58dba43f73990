// Texels read on the CPU as the GPU's samplers read level 0 of a texture: the probe's and the
// image-based light's twin of the shaders' texture reads.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>

#include "scene/drawlist.h"

namespace scene {

// RGBA8 texels of width x height (a texture, or one face of a cube map), rows in memory order
// as uploaded (gpu_scene.cpp), at st: bilinear between texel centres, wrapped per axis as a
// Vulkan sampler wraps.
glm::vec4 sampleBilinear(const uint8_t* texels, uint32_t width, uint32_t height, TextureWrap wrapS,
                         TextureWrap wrapT, glm::vec2 st,
                         TextureBorder border = TextureBorder::TransparentBlack);
// A texture at st as its sampler magnifies level 0 (Texture::sampling): bilinear, or the
// nearest texel.
glm::vec4 sampleTexture(const Texture& tex, glm::vec2 st);

// A cube map (Texture::cube) along direction d, at level 0, as Vulkan picks the face (the
// major axis) and its s t; each face lies upside down in the GPU's cube. No seams: a read
// within half a texel of a face's edge clamps to that face.
glm::vec4 sampleCube(const Texture& tex, glm::vec3 d);

// Vulkan's cube-face selection: the face (+X -X +Y -Y +Z -Z) and s t in [0, 1] along d.
struct CubeCoordinates {
  int face = 0;
  glm::vec2 st{0.5f};
};
CubeCoordinates cubeCoordinates(glm::vec3 d);

}  // namespace scene
