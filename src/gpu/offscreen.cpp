#include "gpu/offscreen.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace gpu {
namespace {

void recordReadback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& readback) {
  VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           .imageExtent = {target.extent.width, target.extent.height, 1}};
  vkCmdCopyImageToBuffer(cmd, target.resolved.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         readback.buffer, 1, &region);
  // Make the copy visible to the host once the fence signals.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void recordDepthReadback(VkCommandBuffer cmd, const RenderTarget& target, const Buffer& readback) {
  VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1},
                           .imageExtent = {target.extent.width, target.extent.height, 1}};
  vkCmdCopyImageToBuffer(cmd, target.depthToCopy().image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         readback.buffer, 1, &region);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

image::Image imageFromReadback(const Buffer& readback, VkExtent2D extent, bool keepAlpha = false) {
  const size_t pixels = size_t(extent.width) * extent.height;
  const Readback read{.extent = extent, .rgba = static_cast<const uint8_t*>(readback.mapped)};
  image::Image out{extent.width, extent.height, std::vector<uint8_t>(pixels * 3)};
  if (!keepAlpha) {
    copyUpright(read, 3, out.rgb.data());
    return out;
  }
  std::vector<uint8_t> rgba(pixels * 4);
  copyUpright(read, 4, rgba.data());
  out.alpha.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const uint8_t a = rgba[i * 4 + 3];
    out.alpha[i] = a;
    for (int c = 0; c < 3; ++c)  // premultiplied -> straight; nothing drawn stays black
      out.rgb[i * 3 + c] = a ? uint8_t(std::min(255, (rgba[i * 4 + c] * 255 + a / 2) / a)) : 0;
  }
  return out;
}

}  // namespace

void copyUpright(const Readback& read, uint32_t channels, uint8_t* out) {
  const uint32_t w = read.extent.width, h = read.extent.height;
  for (uint32_t y = 0; y < h; ++y) {
    const uint8_t* src = read.rgba + size_t(h - 1 - y) * w * 4;
    uint8_t* dst = out + size_t(y) * w * channels;
    if (channels == 4) {
      std::memcpy(dst, src, size_t(w) * 4);
    } else {
      for (uint32_t x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) dst[x * 3 + c] = src[x * 4 + c];
    }
  }
}

OffscreenContext::OffscreenContext(const Device& device) : device_(device), pipelines_(device) {
  if (device_.timestampBits > 0) {
    VkQueryPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                               .queryType = VK_QUERY_TYPE_TIMESTAMP,
                               .queryCount = kPassTimestamps};
    VK_CHECK(vkCreateQueryPool(device_.device, &info, nullptr, &timestamps_));
  }
}

OffscreenContext::~OffscreenContext() {
  if (timestamps_) vkDestroyQueryPool(device_.device, timestamps_, nullptr);
  destroyBuffer(device_, readback_);
  destroyBuffer(device_, depthReadback_);
  destroyRenderTarget(device_, target_);
}

void OffscreenContext::prepareTarget(const RenderSettings& s) {
  if (target_.extent.width == s.width && target_.extent.height == s.height &&
      target_.samples == s.samples && target_.keepsDepth == s.keepDepth &&
      target_.oit.exists() == s.oit && target_.resolved.image)
    return;
  destroyBuffer(device_, readback_);
  destroyBuffer(device_, depthReadback_);
  destroyRenderTarget(device_, target_);
  target_ = createRenderTarget(device_, {s.width, s.height}, s.samples, s.keepDepth, s.oit);
  readback_ = createHostBuffer(device_, VkDeviceSize(s.width) * s.height * 4,
                               VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*cached=*/true);
  if (s.keepDepth)
    depthReadback_ = createHostBuffer(device_, VkDeviceSize(s.width) * s.height * sizeof(float),
                                      VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*cached=*/true);
}

image::Image OffscreenContext::render(const scene::DrawList& drawList,
                                      const RenderSettings& settings) {
  GpuScene scene = createGpuScene(device_, pipelines_, drawList, {.textureFilter = settings.textureFilter});
  try {
    image::Image out = render(scene, {.camera = drawList.camera,
                                      .headlight = drawList.headlight,
                                      .shading = settings.shading,
                                      .noBackground = settings.keepAlpha,
                                      .toneMapping = settings.toneMapping,
                                      .exposure = settings.exposure,
                                      .oit = settings.oit},
                              settings);
    destroyGpuScene(device_, scene);
    return out;
  } catch (...) {
    destroyGpuScene(device_, scene);
    throw;
  }
}

image::Image OffscreenContext::render(const GpuScene& scene, const FrameParams& frame,
                                      const RenderSettings& settings) {
  image::Image out;
  renderRaw(scene, frame, settings,
            [&](const Readback&) { out = imageFromReadback(readback_, target_.extent, settings.keepAlpha); });
  return out;
}

void OffscreenContext::renderRaw(const GpuScene& scene, const FrameParams& frame,
                                 const RenderSettings& settings,
                                 const std::function<void(const Readback&)>& read) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<double>(to - from).count();
  };
  const auto start = Clock::now();
  const double pipelinesBefore = pipelines_.creationSeconds();
  prepareTarget(settings);
  device_.submitAndWait([&](VkCommandBuffer cmd) {
    record(cmd, target_, pipelines_, scene, frame, timestamps_);
    recordReadback(cmd, target_, readback_);
    if (target_.keepsDepth) recordDepthReadback(cmd, target_, depthReadback_);
  });
  const auto drawn = Clock::now();
  read({.extent = target_.extent,
        .rgba = static_cast<const uint8_t*>(readback_.mapped),
        .depth = target_.keepsDepth ? static_cast<const float*>(depthReadback_.mapped) : nullptr});
  lastTimes_.pipelines = pipelines_.creationSeconds() - pipelinesBefore;
  lastTimes_.frame = seconds(start, drawn) - lastTimes_.pipelines;
  lastTimes_.readback = seconds(drawn, Clock::now());
  if (timestamps_) {
    std::array<uint64_t, kPassTimestamps> ticks{};
    if (vkGetQueryPoolResults(device_.device, timestamps_, 0, kPassTimestamps, sizeof(ticks), ticks.data(),
                              sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) == VK_SUCCESS) {
      const double tick = device_.properties.limits.timestampPeriod * 1e-9;  // seconds
      const uint64_t mask = device_.timestampBits >= 64 ? ~0ull : (1ull << device_.timestampBits) - 1;
      lastTimes_.gpuShadowMaps = double((ticks[1] - ticks[0]) & mask) * tick;
      lastTimes_.gpuEnvironmentFilter = double((ticks[2] - ticks[1]) & mask) * tick;
      lastTimes_.gpuCubeCaptures = double((ticks[3] - ticks[2]) & mask) * tick;
      lastTimes_.gpuMainPass = double((ticks[4] - ticks[3]) & mask) * tick;
    }
  }
}

image::Image readTarget(const Device& device, const RenderTarget& target) {
  Buffer readback = createHostBuffer(device, VkDeviceSize(target.extent.width) * target.extent.height * 4,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*cached=*/true);
  try {
    device.submitAndWait([&](VkCommandBuffer cmd) {
      // The picture was written by an earlier submission: wait for it before copying.
      memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      recordReadback(cmd, target, readback);
    });
    image::Image out = imageFromReadback(readback, target.extent);
    destroyBuffer(device, readback);
    return out;
  } catch (...) {
    destroyBuffer(device, readback);
    throw;
  }
}

image::Image renderOffscreen(const Device& device, const scene::DrawList& drawList,
                             const RenderSettings& settings) {
  OffscreenContext context(device);
  return context.render(drawList, settings);
}

}  // namespace gpu
