// --oit: weighted blended order-independent transparency (McGuire and Bavoil, 2013) as X_ITE
// draws it with its OrderIndependentTransparency option. The transparent draws go, in any
// order, into two float targets (a weighted sum of premultiplied colours and the product of
// 1 - alpha; the sum of the weights); one full-screen pass then composes their weighted
// average over the opaque picture. Shapes that intersect, which no sort can order, come out
// the same from every side; the price is an average where sorted blending is exact.
#pragma once
#include <array>
#include <vulkan/vulkan.h>

#include "gpu/device.h"
#include "gpu/resources.h"

namespace gpu {

constexpr VkFormat kOitAccumulatedFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kOitWeightFormat = VK_FORMAT_R16_SFLOAT;

// A render target's two OIT targets, and the descriptor set the compose pass reads them by.
struct OitTargets {
  Image accumulated, weights;  // single-sample: drawn (or resolved) into, then sampled
  Image accumulatedMultisampled, weightsMultisampled;  // only when the target is multisampled
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  bool exists() const { return accumulated.image != VK_NULL_HANDLE; }
};

// The compose pass's set: the two targets as sampled images (oit_compose.frag). The render
// target and the pipeline layout each make one; identical layouts are compatible.
VkDescriptorSetLayout createOitSetLayout(VkDevice device);

OitTargets createOitTargets(const Device& device, VkExtent2D extent, VkSampleCountFlagBits samples);
void destroyOitTargets(const Device& device, OitTargets& targets);

// The blending of the transparent draws into the two targets, as X_ITE's: colour ONE, ONE
// (sums); the first target's alpha ZERO, ONE_MINUS_SRC_ALPHA (the product of 1 - alpha).
std::array<VkPipelineColorBlendAttachmentState, 2> oitBlendAttachments();

// The compose pass: oit_compose.frag over a full-screen triangle, blended ONE,
// ONE_MINUS_SRC_ALPHA into the colour target, at its sample count, with no depth.
VkPipeline createOitComposePipeline(VkDevice device, VkPipelineCache cache, VkPipelineLayout layout,
                                    VkSampleCountFlagBits samples);

// Records the accumulation's start: both targets to attachments and cleared ((0, 0, 0, 1) and
// 0), multisampled ones resolved into the sampled ones at the end; `depth` (the opaque
// draws') loaded and tested, kept only when `storeDepth`.
void beginOitAccumulation(VkCommandBuffer cmd, const OitTargets& targets, const Image& depth,
                          VkExtent2D extent, bool multisampled, bool storeDepth);
// Ends it, and makes both targets readable by the compose pass's fragment shader.
void endOitAccumulation(VkCommandBuffer cmd, const OitTargets& targets);

}  // namespace gpu
