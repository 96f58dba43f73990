#include "gpu/offscreen.h"

namespace gpu {

image::Image renderOffscreen(const Device& device, const scene::DrawList& drawList,
                             const RenderSettings& settings) {
  Renderer renderer(device, settings.shading, settings.samples);
  renderer.upload(drawList);
  VkExtent2D extent{settings.width, settings.height};
  RenderTarget target = createRenderTarget(device, extent, settings.samples);
  Buffer readback = createHostBuffer(device, VkDeviceSize(extent.width) * extent.height * 4,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  device.submitAndWait([&](VkCommandBuffer cmd) {
    renderer.record(cmd, target);
    VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .imageExtent = {extent.width, extent.height, 1}};
    vkCmdCopyImageToBuffer(cmd, target.resolved.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback.buffer, 1, &region);
    // Make the copy visible to the host once the fence signals.
    VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                            .srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                            .srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                            .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                         .memoryBarrierCount = 1,
                         .pMemoryBarriers = &toHost};
    vkCmdPipelineBarrier2(cmd, &dep);
  });

  image::Image out{extent.width, extent.height,
                   std::vector<uint8_t>(size_t(extent.width) * extent.height * 3)};
  const auto* rgba = static_cast<const uint8_t*>(readback.mapped);
  for (size_t i = 0; i < size_t(extent.width) * extent.height; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = rgba[i * 4 + c];
  destroyBuffer(device, readback);
  destroyRenderTarget(device, target);
  return out;
}

}  // namespace gpu
