#include "gpu/renderer.h"

#include <algorithm>
#include <optional>

#include "gpu/cube_captures.h"
#include "gpu/environment_maps.h"
#include "gpu/scene_pass.h"

#include "scene/camera.h"
#include "scene/flatten.h"
#include "scene/layers.h"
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

namespace {

// One pass of the main picture: a layer of a LayerSet (scene::Layer), or the whole scene.
struct LayerPass {
  scene::Camera camera;
  bool headlight = true;
  scene::Fog fog;
  const scene::Background* background = nullptr;  // none: the passes before show through
  bool drawsBackgroundPass = false;  // a gradient or faces: GpuScene::background, this layer's
  VkRect2D rect{};
  std::optional<uint32_t> layer;     // the draws of this layer; none: all of them
};

// Bottom first. The layer the viewer navigates takes the frame's camera and headlight.
std::vector<LayerPass> layerPasses(const GpuScene& scene, const FrameParams& params, VkExtent2D extent) {
  if (scene.layers.empty())
    return {{.camera = params.camera, .headlight = params.headlight, .fog = scene.fog,
             .background = &scene.background, .drawsBackgroundPass = true, .rect = {{0, 0}, extent}}};
  std::vector<LayerPass> passes;
  for (uint32_t i : scene.layerOrder) {
    const scene::Layer& layer = scene.layers[i];
    const scene::PixelRect r = scene::layerPixels(layer.viewport, extent.width, extent.height);
    if (r.width == 0 || r.height == 0) continue;
    const bool active = i == scene.activeLayer;
    passes.push_back({.camera = active ? params.camera : layer.camera,
                      .headlight = active ? params.headlight : layer.headlight,
                      .fog = layer.fog,
                      .background = layer.background ? &*layer.background : nullptr,
                      .drawsBackgroundPass = active,
                      .rect = {{int32_t(r.x), int32_t(r.yUp)}, {r.width, r.height}},
                      .layer = i});
  }
  return passes;
}

glm::vec4 clearColor(const scene::Background& bg, const FrameParams& params) {
  const glm::vec3 sky = bg.skyColor.empty() ? glm::vec3(0.0f) : bg.skyColor[0];  // X3D default: black
  if (params.noBackground) return glm::vec4(0.0f);
  return glm::vec4(scene::toneMapped(sky, params.toneMapping, params.exposure),
                   params.transparentBackground ? 0.0f : 1.0f - bg.transparency);
}

// One LayerPass: its background, its opaque draws, then its transparent ones (--oit: into the
// OIT targets, then composed). The first pass clears the whole target (to its background when
// it covers all of it, else to transparent black) and every pass clears the depth in its
// rectangle. Each resolves what it drew; the multisampled colour is kept for the passes after.
void recordPass(VkCommandBuffer cmd, const RenderTarget& target, Pipelines& pipelines, const GpuScene& scene,
                const FrameParams& params, const LayerPass& pass, bool first, bool last) {
  SceneView view = sceneView(scene, params, pass.camera, pass.rect.extent);
  view.frame.headlight = glm::vec4(scene::headlightFor(pass.camera).direction, pass.headlight ? 1.0f : 0.0f);
  view.frame.fog = glm::vec4(pass.fog.color, pass.fog.visibilityRange);
  view.frame.fogType = static_cast<uint32_t>(pass.fog.type);
  const glm::mat4& viewFromWorld = view.viewFromWorld;
  updateView(cmd, scene, viewFromWorld, target.samples);

  const bool msaa = target.samples != VK_SAMPLE_COUNT_1_BIT;
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 depthStage =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  if (!first)  // the pass before wrote the colour this one loads, and the depth it clears
    memoryBarrier(cmd, colorStage | depthStage,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                  colorStage | depthStage,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

  std::vector<uint32_t> order = drawOrder(scene, viewFromWorld);
  if (pass.layer)
    std::erase_if(order, [&](uint32_t i) { return scene.calls[i].layer != *pass.layer; });
  const size_t firstTransparent = size_t(
      std::find_if(order.begin(), order.end(), [&](uint32_t i) { return scene.calls[i].transparent; }) -
      order.begin());
  // --oit: the opaque pass keeps its colour and depth for the two passes after it (oit.h).
  const bool oit = params.oit && target.oit.exists() && firstTransparent < order.size();

  const VkRect2D whole{{0, 0}, target.extent};
  const bool coversAll = pass.rect.extent.width == whole.extent.width && pass.rect.extent.height == whole.extent.height;
  const bool clearsToBackground = first && coversAll && pass.background;
  const glm::vec4 clear = clearsToBackground ? clearColor(*pass.background, params) : glm::vec4(0.0f);
  const bool keepMultisampled = !last || oit;
  VkRenderingAttachmentInfo color{
      .sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
      .imageView = msaa ? target.multisampled.view : target.resolved.view,
      .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .resolveMode = msaa && !oit ? VK_RESOLVE_MODE_AVERAGE_BIT : VK_RESOLVE_MODE_NONE,
      .resolveImageView = msaa && !oit ? target.resolved.view : VK_NULL_HANDLE,
      .resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      .loadOp = first ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD,
      .storeOp = msaa && !keepMultisampled ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE,
      .clearValue = {.color = {{clear.r, clear.g, clear.b, clear.a}}}};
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
                            .renderArea = first ? whole : pass.rect,
                            .layerCount = 1,
                            .colorAttachmentCount = 1,
                            .pColorAttachments = &color,
                            .pDepthAttachment = &depth};
  vkCmdBeginRendering(cmd, &rendering);
  VkViewport viewport{float(pass.rect.offset.x), float(pass.rect.offset.y), float(pass.rect.extent.width),
                      float(pass.rect.extent.height), 0, 1};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &pass.rect);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1,
                          &scene.sceneSet, 0, nullptr);
  if (pass.background && !params.noBackground) {
    // A layer's background fills its rectangle, over the layers below.
    if (!clearsToBackground) {
      const glm::vec4 c = clearColor(*pass.background, params);
      VkClearAttachment attachment{.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT,
                                   .colorAttachment = 0,
                                   .clearValue = {.color = {{c.r, c.g, c.b, c.a}}}};
      VkClearRect area{.rect = pass.rect, .baseArrayLayer = 0, .layerCount = 1};
      vkCmdClearAttachments(cmd, 1, &attachment, 1, &area);
    }
    if (pass.drawsBackgroundPass && !plainBackground(*pass.background))
      drawBackground(cmd, pipelines, scene, view, pass.camera, target.samples, params);
  }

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
    over.storeOp = msaa && last ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo compose{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                            .renderArea = whole,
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
}

}  // namespace

void record(VkCommandBuffer cmd, const RenderTarget& target, Pipelines& pipelines,
            const GpuScene& scene, const FrameParams& params, VkQueryPool timestamps) {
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

  std::vector<LayerPass> passes = layerPasses(scene, params, target.extent);
  // A LayerSet that draws nothing still clears the picture: one pass of no draws.
  if (passes.empty()) passes.push_back({.camera = params.camera, .rect = {{0, 0}, target.extent}, .layer = UINT32_MAX});
  for (size_t p = 0; p < passes.size(); ++p)
    recordPass(cmd, target, pipelines, scene, params, passes[p], p == 0, p + 1 == passes.size());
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
