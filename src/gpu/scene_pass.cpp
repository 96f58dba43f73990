#include "gpu/scene_pass.h"

#include <algorithm>
#include <numeric>

#include "gpu/renderer.h"
#include "scene/camera.h"
#include "scene/flatten.h"

namespace gpu {

SceneView sceneView(const GpuScene& scene, const FrameParams& params, const scene::Camera& camera,
                    VkExtent2D extent) {
  // The picture is drawn upside down, with OpenGL's bottom-left window origin, and turned
  // upright when it is read back or shown (RenderTarget). Rasterization is the same either
  // way except for where the MSAA samples sit in each pixel: the standard 4x pattern is not
  // symmetric, so a flipped framebuffer mirrors it, and the reference browsers (WebGL) draw
  // in GL's orientation. One-pixel lines and tiny triangles show the difference.
  const glm::mat4 glFromVulkan(glm::vec4(1, 0, 0, 0), glm::vec4(0, -1, 0, 0),
                               glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  SceneView v;
  v.clipFromView = glFromVulkan * scene::clipFromView(camera, extent.width, extent.height);
  v.viewFromWorld = glm::inverse(camera.worldFromView);
  // The headlight is the viewer's (params.camera), in a capture too, as X_ITE lights them.
  v.frame = GpuFrame{.clipFromWorld = v.clipFromView * v.viewFromWorld,
                     .eyeWorld = glm::vec4(camera.position(), params.exposure),
                     .headlight = glm::vec4(scene::headlightFor(params.camera).direction,
                                            params.headlight ? 1.0f : 0.0f),
                     .fog = glm::vec4(scene.fog.color, scene.fog.visibilityRange),
                     .toneMapping = static_cast<uint32_t>(params.toneMapping),
                     .fogType = static_cast<uint32_t>(scene.fog.type),
                     .viewportWidth = extent.width,
                     .viewportHeight = extent.height};
  return v;
}

void updateView(VkCommandBuffer cmd, const GpuScene& scene, const glm::mat4& viewFromWorld,
                VkSampleCountFlagBits samples) {
  const EnvironmentMaps& env = scene.environment;
  const GpuView view{.viewFromWorld = viewFromWorld,
                     .cubeFromWorld = glm::mat4(env.cubeFromWorld),
                     .environment = glm::vec4(env.color, env.specularLevels ? float(env.specularLevels - 1) : 0.0f),
                     .samples = static_cast<uint32_t>(samples)};
  const VkPipelineStageFlags2 shaders =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  memoryBarrier(cmd, shaders, 0, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdUpdateBuffer(cmd, scene.view.buffer, 0, sizeof(view), &view);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, shaders,
                VK_ACCESS_2_UNIFORM_READ_BIT);
}

bool plainBackground(const scene::Background& b) { return b.plain(); }

void drawBackground(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene, const SceneView& view,
                    const scene::Camera& camera, VkSampleCountFlagBits samples, const FrameParams& params) {
  // Directions only: the view's rotation, no translation (the sphere is at infinity).
  glm::mat3 viewFromWorld = glm::transpose(glm::mat3(camera.worldFromView));
  glm::mat4 clipFromBackground =
      view.clipFromView * glm::mat4(viewFromWorld * scene.background.worldFromBackground);
  GpuBackgroundFrame frame{.backgroundFromClip = glm::inverse(clipFromBackground),
                           .skyCount = static_cast<uint32_t>(scene.background.skyColor.size()),
                           .groundCount = static_cast<uint32_t>(scene.background.groundColor.size()),
                           .toneMapping = static_cast<uint32_t>(params.toneMapping),
                           .exposure = params.exposure};
  for (uint32_t i = 0; i < kBackgroundFaces; ++i)
    if (scene.background.faceTextures[i] >= 0) frame.faces |= 1u << i;
  frame.samples = static_cast<uint32_t>(samples);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                    pipelines.get({.kind = PipelineKey::Kind::Background, .samples = samples}));
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.backgroundLayout, 1, 1,
                          &scene.backgroundSet, 0, nullptr);
  vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
  vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
  vkCmdPushConstants(cmd, pipelines.backgroundLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                     0, sizeof(frame), &frame);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

std::vector<uint32_t> drawOrder(const GpuScene& scene, const glm::mat4& viewFromWorld) {
  std::vector<uint32_t> order(scene.calls.size());
  std::iota(order.begin(), order.end(), 0u);
  auto viewDepth = [&](uint32_t i) {
    return (viewFromWorld * glm::vec4(scene.calls[i].worldCenter, 1.0f)).z;  // more negative: farther
  };
  std::stable_partition(order.begin(), order.end(),
                        [&](uint32_t i) { return !scene.calls[i].transparent; });
  auto firstTransparent = std::find_if(order.begin(), order.end(),
                                       [&](uint32_t i) { return scene.calls[i].transparent; });
  std::stable_sort(firstTransparent, order.end(),
                   [&](uint32_t a, uint32_t b) { return viewDepth(a) < viewDepth(b); });
  return order;
}

DrawRecorder::DrawRecorder(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene,
                           const FrameParams& params, VkSampleCountFlagBits samples)
    : cmd_(cmd), pipelines_(pipelines), scene_(scene), shading_(params.shading), samples_(samples) {
  // Tone mapping is the render's, not the scene's: its shader feature is added here.
  features_ = scene.features |
              (params.toneMapping != ToneMapping::None || params.exposure != 1.0f ? FEATURE_TONE_MAPPING : 0u);
}

void DrawRecorder::forget() {
  bound_ = VK_NULL_HANDLE;
  boundTexture_ = UINT32_MAX;
  boundCull_ = VK_CULL_MODE_FLAG_BITS_MAX_ENUM;
  boundFront_ = VK_FRONT_FACE_MAX_ENUM;
}

void DrawRecorder::draw(const std::vector<uint32_t>& order, size_t begin, size_t end, bool intoOitTargets,
                        int32_t skippedTexture) {
  for (size_t n = begin; n < end; ++n) {
    const DrawCall& call = scene_.calls[order[n]];
    if (call.indexCount == 0 || (skippedTexture >= 0 && call.generatedTexture == skippedTexture)) continue;
    VkPipeline pipeline = pipelines_.get({.shading = shading_,
                                          .topology = call.topology,
                                          .blended = call.transparent,
                                          .oit = intoOitTargets,
                                          .samples = samples_,
                                          .features = features_});
    if (pipeline != bound_) {
      vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      bound_ = pipeline;
    }
    if (call.textureSet != boundTexture_) {
      vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_.layout, 1, 1,
                              &scene_.textureSets[call.textureSet], 0, nullptr);
      boundTexture_ = call.textureSet;
    }
    if (call.cullMode != boundCull_) vkCmdSetCullMode(cmd_, boundCull_ = call.cullMode);
    // Upside down, counter-clockwise on screen is clockwise in the framebuffer.
    VkFrontFace front = call.frontFace == VK_FRONT_FACE_COUNTER_CLOCKWISE ? VK_FRONT_FACE_CLOCKWISE
                                                                          : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    if (front != boundFront_) vkCmdSetFrontFace(cmd_, boundFront_ = front);
    if (call.topology == scene::Topology::Lines)  // lines.vert: 6 vertices a segment
      vkCmdDraw(cmd_, call.indexCount / 2 * 6, call.instanceCount, 0, call.firstInstance);
    else
      vkCmdDrawIndexed(cmd_, call.indexCount, call.instanceCount, call.firstIndex, call.vertexOffset,
                       call.firstInstance);
  }
}

}  // namespace gpu
