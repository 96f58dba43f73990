#include "gpu/renderer.h"

#include <algorithm>

#include "gpu/cube_captures.h"
#include "gpu/environment_maps.h"
#include "gpu/scene_pass.h"

#include "scene/camera.h"
#include "scene/flatten.h"
#include "scene/tone_mapping.h"
#include "shared.h"

namespace gpu {

RenderTarget createRenderTarget(const Device& device, VkExtent2D extent,
                                VkSampleCountFlagBits samples, bool keepDepth, bool oit) {
  RenderTarget t{.extent = extent, .samples = samples, .keepsDepth = keepDepth};
  const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
  try {
    // With OIT the multisampled colour is stored between passes: not transient.
    if (msaa)
      t.multisampled = createImage(device, extent, kColorFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                       (oit ? 0 : VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT),
                                   samples);
    if (oit) t.oit = createOitTargets(device, extent, samples);
    t.depth = createImage(device, extent, kDepthFormat,
                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                              (keepDepth && !msaa ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0),
                          samples);
    if (keepDepth && msaa)
      t.depthResolved = createImage(device, extent, kDepthFormat,
                                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                    VK_SAMPLE_COUNT_1_BIT);
    t.resolved = createImage(device, extent, kColorFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_SAMPLE_COUNT_1_BIT);
  } catch (...) {
    destroyRenderTarget(device, t);
    throw;
  }
  return t;
}

void destroyRenderTarget(const Device& device, RenderTarget& t) {
  destroyImage(device, t.multisampled);
  destroyImage(device, t.depth);
  destroyImage(device, t.resolved);
  destroyImage(device, t.depthResolved);
  destroyOitTargets(device, t.oit);
}

void record(VkCommandBuffer cmd, const RenderTarget& target, Pipelines& pipelines,
            const GpuScene& scene, const FrameParams& params, VkQueryPool timestamps) {
  const SceneView view = sceneView(scene, params, params.camera, target.extent);
  const glm::mat4& viewFromWorld = view.viewFromWorld;

  auto stamp = [&](uint32_t query) {
    if (timestamps) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps, query);
  };
  if (timestamps) vkCmdResetQueryPool(cmd, timestamps, 0, kPassTimestamps);
  stamp(0);
  recordShadowMaps(cmd, pipelines, scene);
  stamp(1);
  // An EnvironmentLight's light is filtered before anything drawn reads it.
  recordEnvironmentFilter(cmd, pipelines, scene.environment);
  stamp(2);
  // GeneratedCubeMapTextures see the scene from inside it before the viewer does.
  recordCubeCaptures(cmd, pipelines, scene, params);
  stamp(3);
  updateView(cmd, scene, viewFromWorld);

  const bool msaa = target.samples != VK_SAMPLE_COUNT_1_BIT;
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 depthStage =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  for (const Image* img : {msaa ? &target.multisampled : nullptr, &target.resolved})
    if (img)
      imageBarrier(cmd, img->image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0,
                   colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                   VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT);
  for (const Image* img : {&target.depth, msaa && target.keepsDepth ? &target.depthResolved : nullptr})
    if (img)
      imageBarrier(cmd, img->image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                   depthStage | VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStage | colorStage,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);

  const std::vector<uint32_t> order = drawOrder(scene, viewFromWorld);
  const size_t firstTransparent = size_t(
      std::find_if(order.begin(), order.end(), [&](uint32_t i) { return scene.calls[i].transparent; }) -
      order.begin());
  // --oit: the opaque pass keeps its colour and depth for the two passes after it (oit.h).
  const bool oit = params.oit && target.oit.exists() && firstTransparent < order.size();

  const scene::Background& bg = scene.background;
  const glm::vec3 sky = bg.skyColor.empty() ? glm::vec3(0.0f) : bg.skyColor[0];  // X3D default: black
  const glm::vec3 clear = params.noBackground ? glm::vec3(0.0f) : scene::toneMapped(sky, params.toneMapping, params.exposure);
  VkRenderingAttachmentInfo color{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = msaa ? target.multisampled.view : target.resolved.view,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .resolveMode = msaa && !oit ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE,
      .resolveImageView = msaa && !oit ? target.resolved.view : VK_NULL_HANDLE,
      .resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
      .storeOp = msaa && !oit ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{clear.r, clear.g, clear.b,
                                params.transparentBackground || params.noBackground ? 0.0f : 1.0f - bg.transparency}}}};
  // A kept depth buffer: sample 0 of each pixel (a depth that some surface really has there,
  // where an average would invent one between a surface and the far plane).
  const bool resolveDepth = msaa && target.keepsDepth;
  VkRenderingAttachmentInfo depth{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = target.depth.view,
      .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .resolveMode = resolveDepth ? VK_RESOLVE_MODE_SAMPLE_ZERO_BIT : VK_RESOLVE_MODE_NONE,
      .resolveImageView = resolveDepth ? target.depthResolved.view : VK_NULL_HANDLE,
      .resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
      .storeOp = (target.keepsDepth && !msaa) || oit ? VK_ATTACHMENT_STORE_OP_STORE
                                                     : VK_ATTACHMENT_STORE_OP_DONT_CARE,
      .clearValue = {.depthStencil = {0.0f, 0}}};
  VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                            .renderArea = {{0, 0}, target.extent},
                            .layerCount = 1,
                            .colorAttachmentCount = 1,
                            .pColorAttachments = &color,
                            .pDepthAttachment = &depth};
  vkCmdBeginRendering(cmd, &rendering);
  VkViewport viewport{0, 0, float(target.extent.width), float(target.extent.height), 0, 1};
  VkRect2D scissor{{0, 0}, target.extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1,
                          &scene.sceneSet, 0, nullptr);
  if (!plainBackground(bg) && !params.noBackground)
    drawBackground(cmd, pipelines, scene, view, params.camera, target.samples, params);

  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &scene.vertices.buffer, &offset);
  vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  // One push for every draw: which draw an instance is comes from the instance buffer.
  vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                     0, sizeof(view.frame), &view.frame);
  DrawRecorder calls(cmd, pipelines, scene, params, target.samples);
  calls.draw(order, 0, oit ? firstTransparent : order.size(), false);
  vkCmdEndRendering(cmd);
  if (oit) {
    // The transparent draws into the OIT targets, tested against the opaque depth...
    memoryBarrier(cmd, depthStage, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStage,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    beginOitAccumulation(cmd, target.oit, target.depth, target.extent, msaa,
                         target.keepsDepth && !msaa);
    calls.draw(order, firstTransparent, order.size(), true);
    endOitAccumulation(cmd, target.oit);
    // ... then composed over the opaque picture, which is resolved at the end of this pass.
    memoryBarrier(cmd, colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, colorStage,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo over = color;
    over.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    over.resolveMode = msaa ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE;
    over.resolveImageView = msaa ? target.resolved.view : VK_NULL_HANDLE;
    over.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo compose{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                            .renderArea = {{0, 0}, target.extent},
                            .layerCount = 1,
                            .colorAttachmentCount = 1,
                            .pColorAttachments = &over};
    vkCmdBeginRendering(cmd, &compose);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      pipelines.get({.kind = PipelineKey::Kind::OitCompose, .samples = target.samples}));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.oitLayout, 0, 1,
                            &target.oit.set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
  }
  stamp(4);

  imageBarrier(cmd, target.resolved.image, VK_IMAGE_ASPECT_COLOR_BIT,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT);
  if (target.keepsDepth)
    imageBarrier(cmd, target.depthToCopy().image, VK_IMAGE_ASPECT_DEPTH_BIT,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 // A depth resolve runs in the colour output stage.
                 depthStage | colorStage,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace gpu
