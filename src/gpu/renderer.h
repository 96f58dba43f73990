// Drawing a GpuScene into a RenderTarget: the background, the opaque draws in scene order, then
// the transparent ones back to front (or, with --oit, in any order through oit.h). The window
// and the offscreen path both use it.
#pragma once
#include <vulkan/vulkan.h>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "gpu/oit.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "scene/drawlist.h"

namespace gpu {

// Colour and depth at `samples`, resolved into a single-sample image that can be copied out.
// Its rows run bottom to top (OpenGL's window origin, see record()): readers flip them.
struct RenderTarget {
  VkExtent2D extent{};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  Image multisampled;  // only when samples > 1
  Image depth;
  Image resolved;      // the picture; left in TRANSFER_SRC_OPTIMAL after record()
  // With keepsDepth, the depth buffer is kept too (sample 0 of each pixel when multisampled,
  // in depthResolved) and left in TRANSFER_SRC_OPTIMAL: depthToCopy() is the image to read.
  bool keepsDepth = false;
  Image depthResolved;  // only when keepsDepth and samples > 1
  OitTargets oit;       // only when made for --oit (FrameParams::oit)
  const Image& depthToCopy() const { return samples == VK_SAMPLE_COUNT_1_BIT ? depth : depthResolved; }
};

RenderTarget createRenderTarget(const Device& device, VkExtent2D extent,
                                VkSampleCountFlagBits samples, bool keepDepth = false,
                                bool oit = false);
void destroyRenderTarget(const Device& device, RenderTarget& target);

// What may change from frame to frame without touching the GpuScene.
struct FrameParams {
  scene::Camera camera;
  bool headlight = true;
  Shading shading = Shading::Phong;
  // Clear alpha to 0 instead of 1 - Background.transparency (the colours stay the same).
  bool transparentBackground = false;
  // No background at all (--background transparent): cleared to (0, 0, 0, 0) and no
  // background pass, so the colours read back are premultiplied by the alpha.
  bool noBackground = false;
  ToneMapping toneMapping = ToneMapping::None;  // shaders/tone_mapping.glsl
  float exposure = 1.0f;
  // Transparent draws order-independently (oit.h) when the target has OIT targets; otherwise
  // sorted back to front and blended.
  bool oit = false;
};

// With a pool of kPassTimestamps queries, record() resets it and writes a GPU timestamp before
// the shadow pass, after it, after the environment filter, after the cube-map captures and
// after the main pass (--stats: gpu-shadow-maps, gpu-environment-filter, gpu-cube-captures,
// gpu-main-pass).
inline constexpr uint32_t kPassTimestamps = 5;

// Records clearing and drawing `target`. Pipelines are made on first use (hence not const).
void record(VkCommandBuffer cmd, const RenderTarget& target, Pipelines& pipelines,
            const GpuScene& scene, const FrameParams& frame, VkQueryPool timestamps = VK_NULL_HANDLE);

}  // namespace gpu
