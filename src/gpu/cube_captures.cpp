#include "gpu/cube_captures.h"

#include "gpu/check.h"
#include "gpu/renderer.h"
#include "gpu/scene_pass.h"
#include "scene/tone_mapping.h"

namespace gpu {

void createGeneratedCubeImage(const Device& device, const scene::Texture& texture, GpuTexture& out) {
  out.image = createImage(device, {texture.width, texture.width}, kColorFormat,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                              VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                          VK_SAMPLE_COUNT_1_BIT, 1, 6, true);
  device.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, out.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                 VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    // What X_ITE's cube holds before its first capture, and with update NONE for good.
    const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 0.0f}};
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6};
    vkCmdClearColorImage(cmd, out.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
    imageBarrier(cmd, out.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                 VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
}

std::vector<CubeCapture> createCubeCaptures(const Device& device, const scene::DrawList& list,
                                            const std::vector<GpuTexture>& textures) {
  std::vector<CubeCapture> captures;
  try {
    for (const scene::GeneratedCube& cube : list.generatedCubes) {
      CubeCapture c{.texture = cube.texture + 1,  // GpuScene::textures[0] is the white texel
                    .size = list.textures[cube.texture].width,
                    .worldFromCube = cube.worldFromCube,
                    .update = cube.update};
      captures.push_back(c);
      CubeCapture& made = captures.back();
      for (uint32_t layer = 0; layer < 6; ++layer)
        made.faceViews[layer] = createLayerView(device, textures[made.texture].image, 0, layer);
      made.depth = createImage(device, {made.size, made.size}, kDepthFormat,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_SAMPLE_COUNT_1_BIT);
    }
  } catch (...) {
    destroyCubeCaptures(device, captures);
    throw;
  }
  return captures;
}

void destroyCubeCaptures(const Device& device, std::vector<CubeCapture>& captures) {
  for (CubeCapture& c : captures) {
    for (VkImageView view : c.faceViews)
      if (view) vkDestroyImageView(device.device, view, nullptr);
    destroyImage(device, c.depth);
  }
  captures.clear();
}

glm::mat4 worldFromFaceView(const glm::mat4& worldFromCube, uint32_t layer) {
  // The view's axes in the cube's frame: x (right), y (up), z (backwards: it looks along -z).
  static const glm::vec3 kForward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  const glm::vec3 forward = kForward[layer], up = kUp[layer];
  const glm::vec3 right = glm::cross(forward, up);
  const glm::mat4 cubeFromView(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(-forward, 0), glm::vec4(0, 0, 0, 1));
  return worldFromCube * cubeFromView;
}

namespace {

void recordCapture(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene,
                   const FrameParams& params, const CubeCapture& capture) {
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkPipelineStageFlags2 depthStage =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  const VkPipelineStageFlags2 shaders =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  const VkImage cube = scene.textures[capture.texture].image.image;
  // Last frame's draws sampled it.
  imageBarrier(cmd, cube, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, shaders, 0, colorStage,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  const VkExtent2D extent{capture.size, capture.size};
  const scene::Background& bg = scene.background;
  const glm::vec3 sky = bg.skyColor.empty() ? glm::vec3(0.0f) : bg.skyColor[0];
  const glm::vec3 clear = scene::toneMapped(sky, params.toneMapping, params.exposure);
  scene::Camera camera = params.camera;
  camera.orthographic = false;
  camera.fieldOfView = 1.5707963f;  // 90 degrees: the six views meet at the cube's edges
  for (uint32_t layer = 0; layer < 6; ++layer) {
    camera.worldFromView = worldFromFaceView(capture.worldFromCube, layer);
    const SceneView view = sceneView(scene, params, camera, extent);
    updateView(cmd, scene, view.viewFromWorld, VK_SAMPLE_COUNT_1_BIT);
    // The depth buffer is the last face's (or, at the first, unused).
    imageBarrier(cmd, capture.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStage,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStage,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo color{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = capture.faceViews[layer],
                                    .imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.color = {{clear.r, clear.g, clear.b, 1.0f - bg.transparency}}}};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = capture.depth.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                    .clearValue = {.depthStencil = {0.0f, 0}}};
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, extent},
                              .layerCount = 1,
                              .colorAttachmentCount = 1,
                              .pColorAttachments = &color,
                              .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &rendering);
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 0, 1, &scene.sceneSet, 0,
                            nullptr);
    if (!plainBackground(bg)) drawBackground(cmd, pipelines, scene, view, camera, VK_SAMPLE_COUNT_1_BIT, params);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &scene.vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdPushConstants(cmd, pipelines.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(view.frame), &view.frame);
    const std::vector<uint32_t> order = drawOrder(scene, view.viewFromWorld);
    DrawRecorder(cmd, pipelines, scene, params, VK_SAMPLE_COUNT_1_BIT)
        .draw(order, 0, order.size(), false, int32_t(capture.texture));
    vkCmdEndRendering(cmd);
  }
  imageBarrier(cmd, cube, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, colorStage, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               shaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace

void recordCubeCaptures(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene,
                        const FrameParams& params) {
  for (const CubeCapture& capture : scene.captures) {
    if (capture.update == scene::CubeUpdate::None ||
        (capture.update == scene::CubeUpdate::NextFrameOnly && capture.captured))
      continue;
    recordCapture(cmd, pipelines, scene, params, capture);
    capture.captured = true;
  }
}

}  // namespace gpu
