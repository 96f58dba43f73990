#include "gpu/shadow_maps.h"

#include "gpu/check.h"
#include "gpu/gpu_scene.h"
#include "scene/shadows.h"
#include "shared.h"

namespace gpu {

std::vector<ShadowMap> placeShadowMaps(const scene::DrawList& list, std::vector<GpuLight>& lights) {
  // Vulkan's depth runs 0 to 1 where OpenGL's runs -1 to 1: z' = (z + w) / 2 stores the same
  // depths X_ITE's map holds, which the lookup (shadowMapFromClip) compares with.
  const glm::mat4 vulkanFromGl(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                               glm::vec4(0, 0, 0.5f, 0), glm::vec4(0, 0, 0.5f, 1));
  std::vector<ShadowMap> maps;
  for (uint32_t i = 0; i < list.lights.size(); ++i) {
    std::optional<scene::ShadowMapPlan> plan = scene::planShadowMap(list, i);
    if (!plan) continue;
    lights[i].shadowMap = static_cast<uint32_t>(maps.size());
    lights[i].shadowFromWorld = plan->lookupFromWorld;
    ShadowMap map{.light = i};
    for (const scene::ShadowView& v : plan->views)
      map.views.push_back({vulkanFromGl * v.clipFromWorld, v.viewport});
    maps.push_back(std::move(map));
  }
  return maps;
}

ShadowMaps createShadowMaps(const Device& device, std::vector<ShadowMap> maps) {
  ShadowMaps s{.maps = std::move(maps)};
  const uint32_t layers = std::max<uint32_t>(1, static_cast<uint32_t>(s.maps.size()));
  const uint32_t size = s.maps.empty() ? 1 : SHADOW_MAP_SIZE;
  try {
    s.depth = createImage(device, {size, size}, kDepthFormat,
                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                          VK_SAMPLE_COUNT_1_BIT, 1, layers);
    for (uint32_t layer = 0; layer < layers; ++layer) s.layerViews.push_back(createLayerView(device, s.depth, 0, layer));
    VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                             .magFilter = VK_FILTER_NEAREST,
                             .minFilter = VK_FILTER_NEAREST,
                             .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                             .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};
    VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &s.sampler));
  } catch (...) {
    destroyShadowMaps(device, s);
    throw;
  }
  return s;
}

void destroyShadowMaps(const Device& device, ShadowMaps& s) {
  for (VkImageView v : s.layerViews) vkDestroyImageView(device.device, v, nullptr);
  if (s.sampler) vkDestroySampler(device.device, s.sampler, nullptr);
  destroyImage(device, s.depth);
  s = {};
}

void recordShadowMaps(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene) {
  const ShadowMaps& s = scene.shadowMaps;
  const VkPipelineStageFlags2 depthStage =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  const VkPipelineStageFlags2 readers =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  // After the last frame's reads (a frame in flight may still sample the maps).
  imageBarrier(cmd, s.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
               VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, readers, 0, depthStage,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  const uint32_t size = s.maps.empty() ? 1 : SHADOW_MAP_SIZE;
  for (uint32_t layer = 0; layer < s.layerViews.size(); ++layer) {
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = s.layerViews[layer],
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};  // nothing
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, {size, size}},
                              .layerCount = 1,
                              .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &rendering);
    if (layer < s.maps.size()) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                        pipelines.get({.kind = PipelineKey::Kind::Shadow}));
      vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
      vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1,
                              &scene.sceneSet, 0, nullptr);
      VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &scene.vertices.buffer, &offset);
      vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      for (const ShadowMap::View& view : s.maps[layer].views) {
        // Rows as OpenGL's: the view's bottom (NDC y -1) is the viewport's first row, as in
        // X_ITE's map, where the lookup expects it.
        const glm::vec4 vp = view.viewport * float(size);
        VkViewport viewport{vp.x, vp.y, vp.z, vp.w, 0, 1};
        VkRect2D scissor{{int32_t(vp.x), int32_t(vp.y)}, {uint32_t(vp.z), uint32_t(vp.w)}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        GpuShadowFrame frame{.clipFromWorld = view.clipFromWorld, .light = s.maps[layer].light};
        vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                           0, sizeof(frame), &frame);
        for (const DrawCall& call : scene.calls)
          if (call.topology == scene::Topology::Triangles && call.indexCount > 0 && call.castsShadow)
            vkCmdDrawIndexed(cmd, call.indexCount, call.instanceCount, call.firstIndex,
                             call.vertexOffset, call.firstInstance);
      }
    }
    vkCmdEndRendering(cmd);
  }
  imageBarrier(cmd, s.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, depthStage,
               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, readers, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace gpu
