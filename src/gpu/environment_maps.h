// An EnvironmentLight's cube map (scene::EnvironmentLighting) made into image-based light, as
// X_ITE makes it, by a pass before the first frame of a GpuScene (environment_filter.frag):
//   - a diffuse cube: the source's light over the hemisphere around each direction, cosine-
//     weighted (2048 samples a texel, as X_ITE), 16 texels a side, since it is smooth (X_ITE
//     keeps the source's size);
//   - a specular cube of the source's size whose level k is its GGX filter of roughness
//     k / (levels - 1) (512 samples a texel, X_ITE 1024; level 0 is the source itself);
//   - the split-sum BRDF table over (N.V, roughness) that X_ITE reads from its lut_ggx.png.
// The sizes and counts are measured on scenes/environment_light.x3d (128-texel faces, lavapipe):
// X_ITE's 1024 specular samples and a 32-texel diffuse cube took 1.64 s and matched X_ITE
// within MAE 0.534; these take 0.8-1.0 s for MAE 0.542 (16 and 256: 0.49 s, MAE 0.540).
// All R16G16B16A16_SFLOAT, in linear colour (X_ITE: RGBA8 marked linear). physical.glsl reads
// them for the draws the light reaches (environmentLight()).
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <vector>

#include "gpu/device.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "scene/drawlist.h"

namespace gpu {

inline constexpr VkFormat kEnvironmentFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

struct EnvironmentMaps {
  Image diffuse, specular, brdfTable;
  VkSampler sampler = VK_NULL_HANDLE;  // trilinear, clamped: the source and all three
  uint32_t sourceTexture = 0;  // into DrawList::textures
  uint32_t sourceSize = 0, specularLevels = 0, diffuseSize = 0;
  // What each filter draw renders into: the specular cube's (level, face) views level by
  // level, then the diffuse cube's six faces.
  std::vector<VkImageView> targets;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;  // the source cube (Pipelines::filterSetLayout)
  glm::mat3 cubeFromWorld{1.0f};
  glm::vec3 color{0.0f};
  // Filtered for this GpuScene (record() sets it; the scene is otherwise read-only there).
  mutable bool filtered = false;
  bool exists() const { return set != VK_NULL_HANDLE; }
};

// What Pipelines makes the filter pipeline with.
VkDescriptorSetLayout createEnvironmentFilterSetLayout(VkDevice device);
VkPipelineLayout createEnvironmentFilterLayout(VkDevice device, VkDescriptorSetLayout set);
VkPipeline createEnvironmentFilterPipeline(VkDevice device, VkPipelineCache cache, VkPipelineLayout layout);

// For list.environment (none: an empty EnvironmentMaps), whose source cube is
// `source` (GpuScene's texture of it, with its mipmaps), sourceSize texels a side.
EnvironmentMaps createEnvironmentMaps(const Device& device, const Pipelines& pipelines,
                                      const scene::DrawList& list, const Image& source,
                                      uint32_t sourceSize);
void destroyEnvironmentMaps(const Device& device, EnvironmentMaps& maps);

// Records the filter passes, once per EnvironmentMaps (before any pass that draws the scene:
// the images are undefined until then), leaving the three images SHADER_READ_ONLY_OPTIMAL.
void recordEnvironmentFilter(VkCommandBuffer cmd, Pipelines& pipelines, const EnvironmentMaps& maps);

}  // namespace gpu
