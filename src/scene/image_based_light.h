// The CPU twin of an EnvironmentLight's light (gpu/environment_maps.h, physical.glsl's
// environmentLight()), for the probe: the texels of the filtered maps that the GPU reads at a
// point, each filtered here as environment_filter.frag filters it, then interpolated as the
// GPU's samplers do (bilinear, across a face's edges, and linear between specular levels). The
// source itself is read as the probe reads cube maps (texel_sampling.h: clamped to each face).
#pragma once
#include <cstdint>
#include <glm/glm.hpp>

#include "scene/drawlist.h"

namespace scene {

// What the GPU filters (gpu/environment_maps.h says why these sizes and counts).
inline constexpr uint32_t kEnvironmentDiffuseSize = 16;  // at most; the source's if smaller
inline constexpr uint32_t kBrdfTableSize = 64;
inline constexpr uint32_t kDiffuseSamples = 2048, kSpecularSamples = 512, kBrdfTableSamples = 512;

// The light's linear contribution at a point of a PhysicalMaterial with unit normal N seen
// along V (towards the eye), split as the probe shows the other lights: `diffuse` the part
// of the diffuse cube that reaches the eye, `specular` the rest.
struct EnvironmentTerms {
  glm::vec3 diffuse{0.0f}, specular{0.0f};
  float occlusion = 1.0f;  // the occlusion texture's factor, already applied to both
};
EnvironmentTerms environmentTerms(const DrawList& list, glm::vec3 base, float metallic, float roughness,
                                  glm::vec3 N, glm::vec3 V);

}  // namespace scene
