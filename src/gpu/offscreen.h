// Renders DrawLists into images in memory: draw, resolve, copy to a host buffer, read. An
// OffscreenContext keeps the pipelines, the target and the readback buffer between renders, so
// many scenes or frames cost one device start-up.
#pragma once
#include <functional>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "gpu/pipelines.h"
#include "gpu/renderer.h"
#include "image/image.h"
#include "scene/drawlist.h"

namespace gpu {

struct RenderSettings {
  uint32_t width = 800, height = 600;
  Shading shading = Shading::Phong;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;  // must be supported (see Device)
  TextureFilter textureFilter = TextureFilter::Trilinear;
  ToneMapping toneMapping = ToneMapping::None;  // with `exposure`: FrameParams
  float exposure = 1.0f;
  bool keepDepth = false;  // read the depth buffer back too (renderRaw)
  // render(): the picture with its alpha, its colours divided by it (FrameParams::noBackground
  // leaves them premultiplied), as a PNG with a transparent background stores them.
  bool keepAlpha = false;
  bool oit = false;  // the target gets OIT targets (oit.h); FrameParams::oit uses them
};

// What a render read back, in the target's bottom-up rows: RGBA8, and with keepDepth the
// depth buffer's values (reversed: 1 at the near plane, 0 where nothing was drawn). Valid
// only during the call it is passed to.
struct Readback {
  VkExtent2D extent{};
  const uint8_t* rgba = nullptr;
  const float* depth = nullptr;  // null without keepDepth
};

// The readback's bottom-up RGBA rows, upright, into `out` (width * height * channels bytes):
// RGB with 3 channels, RGBA with 4. The one copy a picture takes out of mapped memory.
void copyUpright(const Readback& read, uint32_t channels, uint8_t* out);

class OffscreenContext {
 public:
  explicit OffscreenContext(const Device& device);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Uploads the scene, renders one frame with its own camera and headlight, and reads it back.
  image::Image render(const scene::DrawList& drawList, const RenderSettings& settings);
  // Renders a frame of a scene already on the device.
  image::Image render(const GpuScene& scene, const FrameParams& frame, const RenderSettings& settings);
  // The same frame, handed to `read` as mapped, so a caller converts it once into its own
  // layout (libvkx3d's images) instead of through an image::Image.
  void renderRaw(const GpuScene& scene, const FrameParams& frame, const RenderSettings& settings,
                 const std::function<void(const Readback&)>& read);

  Pipelines& pipelines() { return pipelines_; }

  // Where the last render(GpuScene) spent its time (seconds; --stats).
  struct RenderTimes {
    double pipelines = 0;  // pipelines made while recording (first use)
    double frame = 0;      // recording, submitting and waiting for the GPU, minus `pipelines`
    double readback = 0;   // the mapped RGBA rows to the RGB image
    // On the GPU, by timestamps (0 where the queue has none): the shadow pass (shadow_maps.h)
    // and the main pass (background, opaque and transparent draws, the MSAA resolve).
    double gpuShadowMaps = 0, gpuEnvironmentFilter = 0, gpuCubeCaptures = 0, gpuMainPass = 0;
  };
  const RenderTimes& lastTimes() const { return lastTimes_; }

 private:
  void prepareTarget(const RenderSettings& settings);

  const Device& device_;
  Pipelines pipelines_;
  RenderTarget target_;
  Buffer readback_;
  Buffer depthReadback_;  // with keepDepth
  VkQueryPool timestamps_ = VK_NULL_HANDLE;  // kPassTimestamps, where the queue has them
  RenderTimes lastTimes_;
};

// Reads back what `target` holds now (after record(), as the window does for a screenshot):
// a copy through a temporary host buffer, in one submission that waits.
image::Image readTarget(const Device& device, const RenderTarget& target);

image::Image renderOffscreen(const Device& device, const scene::DrawList& drawList,
                             const RenderSettings& settings);

}  // namespace gpu
