// A pipeline that draws one triangle over its target (fullscreen.vert) with a fragment shader
// of its own: the --oit compose pass (oit.h) and the environment prefilter
// (environment_maps.h). No vertex input, depth or culling; dynamic viewport and scissor.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

namespace gpu {

struct FullscreenPipelineInfo {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  const uint32_t* fragmentCode = nullptr;  // SPIR-V
  size_t fragmentBytes = 0;
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // The colour attachment's blend state; null: written as is.
  const VkPipelineColorBlendAttachmentState* blend = nullptr;
};

VkPipeline createFullscreenPipeline(VkDevice device, VkPipelineCache cache, const FullscreenPipelineInfo& info);

}  // namespace gpu
