// What every pass that draws the scene from a camera records: the main pass (renderer.cpp)
// and the cube-map captures (cube_captures.cpp). One view's matrices and frame block, the
// per-view uniform buffer, the background, and the draw calls in their order.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/gpu_scene.h"
#include "gpu/pipelines.h"
#include "scene/camera.h"
#include "shared.h"

namespace gpu {

struct FrameParams;

// `camera` drawn into a target of `extent`, in OpenGL's orientation (see record()).
struct SceneView {
  glm::mat4 clipFromView, viewFromWorld;
  GpuFrame frame;  // the push constants of the mesh pipelines
};
SceneView sceneView(const GpuScene& scene, const FrameParams& params, const scene::Camera& camera,
                    VkExtent2D extent);

// The per-view uniform buffer, written in the command stream: after every earlier view's
// shaders have read it (a frame in flight may still be drawing), before this view's read it.
// It holds the view's viewFromWorld and the scene's environment light.
void updateView(VkCommandBuffer cmd, const GpuScene& scene, const glm::mat4& viewFromWorld,
                VkSampleCountFlagBits samples);

// A single sky colour is the clear colour; a gradient or faces are drawn by drawBackground.
bool plainBackground(const scene::Background& b);
void drawBackground(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene, const SceneView& view,
                    const scene::Camera& camera, VkSampleCountFlagBits samples, const FrameParams& params);

// Opaque draws in scene order, then transparent ones from the farthest to the nearest centre.
std::vector<uint32_t> drawOrder(const GpuScene& scene, const glm::mat4& viewFromWorld);

// Records draw calls with the pipelines they need, binding only what changes from one to the
// next. The scene set, vertex and index buffers and push constants must be bound.
class DrawRecorder {
 public:
  DrawRecorder(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene, const FrameParams& params,
               VkSampleCountFlagBits samples);
  // scene.calls[order[n]] for n in [begin, end); into --oit's targets when `intoOitTargets`;
  // leaving out the calls that sample the texture `skippedTexture` (a capture's own cube).
  void draw(const std::vector<uint32_t>& order, size_t begin, size_t end, bool intoOitTargets,
            int32_t skippedTexture = -1);
  // The pipeline state is unknown again (another pipeline layout was bound in between).
  void forget();

 private:
  VkCommandBuffer cmd_;
  Pipelines& pipelines_;
  const GpuScene& scene_;
  Shading shading_;
  VkSampleCountFlagBits samples_;
  uint32_t features_;
  VkPipeline bound_ = VK_NULL_HANDLE;
  uint32_t boundTexture_ = UINT32_MAX;
  VkCullModeFlags boundCull_ = VK_CULL_MODE_FLAG_BITS_MAX_ENUM;
  VkFrontFace boundFront_ = VK_FRONT_FACE_MAX_ENUM;
};

}  // namespace gpu
