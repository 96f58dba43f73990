#include "gpu/oit.h"

#include "gpu/check.h"
#include "gpu/fullscreen_pipeline.h"
#include "gpu/pipelines.h"
#include "oit_compose_frag.h"

namespace gpu {

VkDescriptorSetLayout createOitSetLayout(VkDevice device) {
  std::array<VkDescriptorSetLayoutBinding, 2> bindings{};
  for (uint32_t i = 0; i < bindings.size(); ++i)
    bindings[i] = {.binding = i,
                   .descriptorType = VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,
                   .descriptorCount = 1,
                   .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
  VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                       .bindingCount = uint32_t(bindings.size()),
                                       .pBindings = bindings.data()};
  VkDescriptorSetLayout layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return layout;
}

OitTargets createOitTargets(const Device& device, VkExtent2D extent, VkSampleCountFlagBits samples) {
  OitTargets t;
  try {
    const VkImageUsageFlags drawn = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (samples != VK_SAMPLE_COUNT_1_BIT) {
      t.accumulatedMultisampled = createImage(device, extent, kOitAccumulatedFormat,
                                              drawn | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples);
      t.weightsMultisampled = createImage(device, extent, kOitWeightFormat,
                                          drawn | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples);
    }
    t.accumulated = createImage(device, extent, kOitAccumulatedFormat, drawn | VK_IMAGE_USAGE_SAMPLED_BIT,
                                VK_SAMPLE_COUNT_1_BIT);
    t.weights = createImage(device, extent, kOitWeightFormat, drawn | VK_IMAGE_USAGE_SAMPLED_BIT,
                            VK_SAMPLE_COUNT_1_BIT);
    t.setLayout = createOitSetLayout(device.device);
    t.set = allocateSingleSet(device, t.setLayout, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 2, &t.pool);
    std::array<VkDescriptorImageInfo, 2> images{{
        {.imageView = t.accumulated.view, .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {.imageView = t.weights.view, .imageLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}}};
    std::array<VkWriteDescriptorSet, 2> writes{};
    for (uint32_t i = 0; i < writes.size(); ++i)
      writes[i] = {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                   .dstSet = t.set,
                   .dstBinding = i,
                   .descriptorCount = 1,
                   .descriptorType = VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,
                   .pImageInfo = &images[i]};
    vkUpdateDescriptorSets(device.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
  } catch (...) {
    destroyOitTargets(device, t);
    throw;
  }
  return t;
}

void destroyOitTargets(const Device& device, OitTargets& t) {
  for (Image* image : {&t.accumulated, &t.weights, &t.accumulatedMultisampled, &t.weightsMultisampled})
    destroyImage(device, *image);
  if (t.pool) vkDestroyDescriptorPool(device.device, t.pool, nullptr);
  if (t.setLayout) vkDestroyDescriptorSetLayout(device.device, t.setLayout, nullptr);
  t.pool = VK_NULL_HANDLE, t.setLayout = VK_NULL_HANDLE, t.set = VK_NULL_HANDLE;
}

std::array<VkPipelineColorBlendAttachmentState, 2> oitBlendAttachments() {
  const VkColorComponentFlags rgba = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendAttachmentState sums{.blendEnable = VK_TRUE,
                                           .srcColorBlendFactor = VK_BLEND_FACTOR_ONE,
                                           .dstColorBlendFactor = VK_BLEND_FACTOR_ONE,
                                           .colorBlendOp = VK_BLEND_OP_ADD,
                                           .srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO,
                                           .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
                                           .alphaBlendOp = VK_BLEND_OP_ADD,
                                           .colorWriteMask = rgba};
  // The same for both (the weights' target has R only), as X_ITE's one blend function is, and
  // as Vulkan asks without its independentBlend feature.
  return {sums, sums};
}

VkPipeline createOitComposePipeline(VkDevice device, VkPipelineCache cache, VkPipelineLayout layout,
                                    VkSampleCountFlagBits samples) {
  const VkPipelineColorBlendAttachmentState over{
      .blendEnable = VK_TRUE,
      .srcColorBlendFactor = VK_BLEND_FACTOR_ONE,
      .dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .colorBlendOp = VK_BLEND_OP_ADD,
      .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
      .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA,
      .alphaBlendOp = VK_BLEND_OP_ADD,
      .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                        VK_COLOR_COMPONENT_A_BIT};
  return createFullscreenPipeline(device, cache,
                                  {.layout = layout,
                                   .fragmentCode = oit_compose_frag_spv,
                                   .fragmentBytes = sizeof(oit_compose_frag_spv),
                                   .colorFormat = kColorFormat,
                                   .samples = samples,
                                   .blend = &over});
}

void beginOitAccumulation(VkCommandBuffer cmd, const OitTargets& t, const Image& depth,
                          VkExtent2D extent, bool multisampled, bool storeDepth) {
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  // Last frame's compose pass read the sampled ones.
  for (const Image* image : {&t.accumulated, &t.weights, &t.accumulatedMultisampled, &t.weightsMultisampled})
    if (image->image)
      imageBarrier(cmd, image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                   colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  auto attachment = [&](const Image& drawn, const Image& resolved, VkClearColorValue clear) {
    return VkRenderingAttachmentInfo{
        .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
        .imageView = multisampled ? drawn.view : resolved.view,
        .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        .resolveMode = multisampled ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE,
        .resolveImageView = multisampled ? resolved.view : VK_NULL_HANDLE,
        .resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
        .storeOp = multisampled ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
        .clearValue = {.color = clear}};
  };
  std::array<VkRenderingAttachmentInfo, 2> colors{
      attachment(t.accumulatedMultisampled, t.accumulated, {{0.0f, 0.0f, 0.0f, 1.0f}}),
      attachment(t.weightsMultisampled, t.weights, {{0.0f, 0.0f, 0.0f, 0.0f}})};
  VkRenderingAttachmentInfo depthAttachment{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = depth.view,
      .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = storeDepth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE};
  VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                            .renderArea = {{0, 0}, extent},
                            .layerCount = 1,
                            .colorAttachmentCount = uint32_t(colors.size()),
                            .pColorAttachments = colors.data(),
                            .pDepthAttachment = &depthAttachment};
  vkCmdBeginRendering(cmd, &rendering);
}

void endOitAccumulation(VkCommandBuffer cmd, const OitTargets& t) {
  vkCmdEndRendering(cmd);
  for (const Image* image : {&t.accumulated, &t.weights})
    imageBarrier(cmd, image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace gpu
