// A scene::Texture on the device: its sampler as its TextureSampling says, and its texels
// with their mip chain (made on the CPU, image/mipmaps.h) uploaded through staging.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "scene/drawlist.h"

namespace gpu {

VkSampler createSampler(const Device& device, const scene::TextureSampling& sampling,
                        uint32_t mipLevels, TextureFilter filter);

// Uploads every level of the mip chain in one copy and leaves the image
// SHADER_READ_ONLY_OPTIMAL; `out` gets the image and its sampler.
void uploadTexture(const Device& device, const scene::Texture& tex, TextureFilter filter,
                   GpuTexture& out);

}  // namespace gpu
