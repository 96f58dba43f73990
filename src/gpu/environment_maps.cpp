#include "gpu/environment_maps.h"

#include <bit>

#include "environment_filter_frag.h"
#include "gpu/check.h"
#include "gpu/fullscreen_pipeline.h"
#include "scene/image_based_light.h"
#include "shared.h"

namespace gpu {
namespace {

// The sizes and counts the probe's twin filters with too.
using scene::kBrdfTableSamples, scene::kBrdfTableSize, scene::kDiffuseSamples, scene::kSpecularSamples;
constexpr uint32_t kDiffuseSize = scene::kEnvironmentDiffuseSize;

VkSampler createClampedSampler(const Device& device) {
  VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                           .magFilter = VK_FILTER_LINEAR,
                           .minFilter = VK_FILTER_LINEAR,
                           .mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR,
                           .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                           .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                           .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                           .maxLod = VK_LOD_CLAMP_NONE};
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &sampler));
  return sampler;
}

// One filter draw into `target`, size x size texels.
void drawFilter(VkCommandBuffer cmd, VkPipelineLayout layout, VkImageView target, uint32_t size,
                const GpuFilterFrame& frame) {
  VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                  .imageView = target,
                                  .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                  .loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                  .storeOp = VK_ATTACHMENT_STORE_OP_STORE};
  VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                            .renderArea = {{0, 0}, {size, size}},
                            .layerCount = 1,
                            .colorAttachmentCount = 1,
                            .pColorAttachments = &color};
  vkCmdBeginRendering(cmd, &rendering);
  VkViewport viewport{0.0f, 0.0f, float(size), float(size), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {size, size}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(frame), &frame);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace

VkDescriptorSetLayout createEnvironmentFilterSetLayout(VkDevice device) {
  VkDescriptorSetLayoutBinding binding{.binding = 0,
                                       .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       .descriptorCount = 1,
                                       .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT};
  VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                       .bindingCount = 1,
                                       .pBindings = &binding};
  VkDescriptorSetLayout layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return layout;
}

VkPipelineLayout createEnvironmentFilterLayout(VkDevice device, VkDescriptorSetLayout set) {
  VkPushConstantRange push{.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT, .size = sizeof(GpuFilterFrame)};
  VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                  .setLayoutCount = 1,
                                  .pSetLayouts = &set,
                                  .pushConstantRangeCount = 1,
                                  .pPushConstantRanges = &push};
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  return layout;
}

VkPipeline createEnvironmentFilterPipeline(VkDevice device, VkPipelineCache cache, VkPipelineLayout layout) {
  return createFullscreenPipeline(device, cache,
                                  {.layout = layout,
                                   .fragmentCode = environment_filter_frag_spv,
                                   .fragmentBytes = sizeof(environment_filter_frag_spv),
                                   .colorFormat = kEnvironmentFormat});
}

EnvironmentMaps createEnvironmentMaps(const Device& device, const Pipelines& pipelines,
                                      const scene::DrawList& list, const Image& source,
                                      uint32_t sourceSize) {
  EnvironmentMaps m;
  if (!list.environment) return m;
  try {
    m.cubeFromWorld = list.environment->cubeFromWorld;
    m.color = list.environment->color;
    m.sourceTexture = list.environment->texture;
    m.sourceSize = sourceSize;
    m.specularLevels = uint32_t(std::bit_width(sourceSize));  // down to 1x1, as X_ITE's
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    m.diffuseSize = std::min(sourceSize, kDiffuseSize);
    m.specular = createImage(device, {sourceSize, sourceSize}, kEnvironmentFormat, usage,
                             VK_SAMPLE_COUNT_1_BIT, m.specularLevels, 6, true);
    m.diffuse = createImage(device, {m.diffuseSize, m.diffuseSize}, kEnvironmentFormat, usage,
                            VK_SAMPLE_COUNT_1_BIT, 1, 6, true);
    m.brdfTable = createImage(device, {kBrdfTableSize, kBrdfTableSize}, kEnvironmentFormat, usage,
                              VK_SAMPLE_COUNT_1_BIT);
    for (uint32_t level = 0; level < m.specularLevels; ++level)
      for (uint32_t face = 0; face < 6; ++face) m.targets.push_back(createLayerView(device, m.specular, level, face));
    for (uint32_t face = 0; face < 6; ++face) m.targets.push_back(createLayerView(device, m.diffuse, 0, face));
    m.sampler = createClampedSampler(device);
    m.set = allocateSingleSet(device, pipelines.filterSetLayout, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                              &m.pool);
    VkDescriptorImageInfo image{m.sampler, source.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = m.set,
                               .dstBinding = 0,
                               .descriptorCount = 1,
                               .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                               .pImageInfo = &image};
    vkUpdateDescriptorSets(device.device, 1, &write, 0, nullptr);
  } catch (...) {
    destroyEnvironmentMaps(device, m);
    throw;
  }
  return m;
}

void destroyEnvironmentMaps(const Device& device, EnvironmentMaps& m) {
  for (VkImageView view : m.targets) vkDestroyImageView(device.device, view, nullptr);
  for (Image* image : {&m.diffuse, &m.specular, &m.brdfTable}) destroyImage(device, *image);
  if (m.sampler) vkDestroySampler(device.device, m.sampler, nullptr);
  if (m.pool) vkDestroyDescriptorPool(device.device, m.pool, nullptr);
  m = {};
}

void recordEnvironmentFilter(VkCommandBuffer cmd, Pipelines& pipelines, const EnvironmentMaps& m) {
  if (!m.exists() || m.filtered) return;
  m.filtered = true;
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 shaders = VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  struct Target {
    const Image* image;
    uint32_t levels;
  };
  const std::array<Target, 3> images{{{&m.specular, m.specularLevels}, {&m.diffuse, 1}, {&m.brdfTable, 1}}};
  for (const Target& t : images)
    imageBarrier(cmd, t.image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0, colorStage,
                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, 0, t.levels);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    pipelines.get({.kind = PipelineKey::Kind::EnvironmentFilter}));
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.filterLayout, 0, 1, &m.set, 0,
                          nullptr);
  // X_ITE mirrors the directions of ComposedCubeMapTexture and ImageCubeMapTexture sources in
  // x (EnvironmentLight's flipX); vkx3d's cubes hold the texels X_ITE's do.
  size_t view = 0;
  for (uint32_t level = 0; level < m.specularLevels; ++level) {
    const uint32_t size = std::max(m.sourceSize >> level, 1u);
    const float roughness = m.specularLevels > 1 ? float(level) / float(m.specularLevels - 1) : 0.0f;
    for (uint32_t face = 0; face < 6; ++face)
      drawFilter(cmd, pipelines.filterLayout, m.targets[view++], size,
                 {.face = face,
                  .distribution = FILTER_GGX,
                  // Roughness 0 reflects: every sample is the texel's own direction.
                  .sampleCount = level == 0 ? 1u : kSpecularSamples,
                  .roughness = roughness,
                  .targetSize = float(size),
                  .flipX = -1.0f});
  }
  for (uint32_t face = 0; face < 6; ++face)
    drawFilter(cmd, pipelines.filterLayout, m.targets[view++], m.diffuseSize,
               {.face = face,
                .distribution = FILTER_LAMBERTIAN,
                .sampleCount = kDiffuseSamples,
                .targetSize = float(m.diffuseSize),
                .flipX = -1.0f});
  drawFilter(cmd, pipelines.filterLayout, m.brdfTable.view, kBrdfTableSize,
             {.distribution = FILTER_BRDF_TABLE, .sampleCount = kBrdfTableSamples,
              .targetSize = float(kBrdfTableSize)});
  for (const Target& t : images)
    imageBarrier(cmd, t.image->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 shaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, t.levels);
}

}  // namespace gpu
