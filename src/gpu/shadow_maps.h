// The shadow pass: one depth layer of SHADOW_MAP_SIZE squared texels per light that casts
// shadows (scene/shadows.h says where each looks: one view, or six for a PointLight, in parts
// of its layer), drawn before every frame's main pass and
// sampled by lighting.glsl through the scene set (binding 7). A scene without such lights has
// one 1x1 layer, cleared, so the binding is always valid.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/device.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "scene/drawlist.h"

namespace gpu {

struct GpuScene;

struct ShadowMap {
  struct View {
    glm::mat4 clipFromWorld;  // Vulkan clip space
    glm::vec4 viewport;       // in [0, 1] of the map (scene::ShadowView)
  };
  uint32_t light;           // into the light buffer
  std::vector<View> views;  // one, or a PointLight's six
};

struct ShadowMaps {
  Image depth;                         // D32, one layer per map; view: all layers
  std::vector<VkImageView> layerViews;  // one per layer, to draw into
  VkSampler sampler = VK_NULL_HANDLE;  // nearest, clamped: lighting.glsl filters
  std::vector<ShadowMap> maps;         // per layer; empty: the 1x1 stand-in
};

// The maps of a DrawList's lights, in light order: the layer each light's GpuLight names.
// Sets `lightLayers` (parallel to list.lights; NO_SHADOW_MAP where none) and the light
// buffer's shadowFromWorld.
std::vector<ShadowMap> placeShadowMaps(const scene::DrawList& list, std::vector<GpuLight>& lights);

ShadowMaps createShadowMaps(const Device& device, std::vector<ShadowMap> maps);
void destroyShadowMaps(const Device& device, ShadowMaps& maps);

// Draws every map and leaves the layers SHADER_READ_ONLY_OPTIMAL for the main pass. Runs
// outside any rendering; the scene set must be the one the main pass binds.
void recordShadowMaps(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene);

}  // namespace gpu
